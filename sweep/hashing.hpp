#pragma once
// Stable 64-bit hashes (FNV-1a) for spec hashes, cache keys and stream keys. They are written to
// results files, so they must never change between builds or platforms.

#include <cstdint>
#include <string>
#include <string_view>

namespace storesep::sweep {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;

/// FNV-1a over bytes, continuing from `state` so several fields can be chained.
std::uint64_t HashBytes(const void* data, std::size_t size, std::uint64_t state = kFnvOffset);
std::uint64_t HashString(std::string_view text, std::uint64_t state = kFnvOffset);
/// Hashes the bit pattern of a double (so -0.0 and 0.0 differ; NaNs hash by payload).
std::uint64_t HashDouble(double value, std::uint64_t state);

/// 16 lower-case hex digits.
std::string HexOf(std::uint64_t value);

}  // namespace storesep::sweep
