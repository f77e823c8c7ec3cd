#pragma once
// Counter-based random streams: the draw for (master seed, run id, parameter name, index) is a
// pure function of those four values (Random123 Philox4x64-10), so results never depend on
// thread count, shard or order, and adding a parameter leaves the other parameters' draws alone.
//
// Thread safety: stateless free functions; safe to call from any thread.

#include <cstdint>
#include <string_view>

namespace storesep::sweep {

/// Key word of a parameter's stream: FNV-1a of its name (sweep/hashing.hpp).
std::uint64_t StreamKeyOf(std::string_view parameter_name);

/// A uniform draw in the open interval (0, 1), with 53 random bits:
/// Philox4x64-10 with key (master_seed, StreamKeyOf(parameter)) and counter (run_id, index, 0, 0),
/// first output word u, mapped to ((u >> 11) + 0.5) * 2^-53.
double UniformDraw(std::uint64_t master_seed, std::uint64_t run_id, std::string_view parameter, std::uint64_t index = 0);

}  // namespace storesep::sweep
