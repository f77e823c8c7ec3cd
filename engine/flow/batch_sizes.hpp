#pragma once
// Size checks at the entry of the batched flow kernels. They stay in release builds (an assert
// would vanish there and let a mismatched batch read or write out of bounds); the cost is one
// comparison per batch call, and the message is built only when the check fails.
//
// Thread safety: pure functions.

#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace storesep::flow {

/// Throws std::invalid_argument "<function>: <first> has size <n> but <second> has size <m>; they
/// must be equal" unless first_size == second_size.
inline void RequireEqualSizes(const char* function, const char* first, Eigen::Index first_size, const char* second,
                              Eigen::Index second_size) {
  if (first_size == second_size) [[likely]] return;
  throw std::invalid_argument(std::string(function) + ": " + first + " has size " + std::to_string(first_size) +
                              " but " + second + " has size " + std::to_string(second_size) +
                              "; they must be equal");
}

}  // namespace storesep::flow
