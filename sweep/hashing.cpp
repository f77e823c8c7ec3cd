#include "sweep/hashing.hpp"

#include <cstring>

namespace storesep::sweep {

std::uint64_t HashBytes(const void* data, std::size_t size, std::uint64_t state) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    state ^= bytes[i];
    state *= 1099511628211ull;
  }
  return state;
}

std::uint64_t HashString(std::string_view text, std::uint64_t state) {
  // The length goes in first so that ("ab","c") and ("a","bc") chain to different hashes.
  const std::uint64_t length = text.size();
  state = HashBytes(&length, sizeof length, state);
  return HashBytes(text.data(), text.size(), state);
}

std::uint64_t HashDouble(double value, std::uint64_t state) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return HashBytes(&bits, sizeof bits, state);
}

std::string HexOf(std::uint64_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i) {
    text[static_cast<std::size_t>(i)] = kDigits[value & 0xf];
    value >>= 4;
  }
  return text;
}

}  // namespace storesep::sweep
