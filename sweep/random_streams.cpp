#include "sweep/random_streams.hpp"

#include <Random123/philox.h>

#include "sweep/hashing.hpp"

namespace storesep::sweep {

std::uint64_t StreamKeyOf(std::string_view parameter_name) { return HashString(parameter_name); }

double UniformDraw(std::uint64_t master_seed, std::uint64_t run_id, std::string_view parameter, std::uint64_t index) {
  r123::Philox4x64 generator;
  const r123::Philox4x64::key_type key = {{master_seed, StreamKeyOf(parameter)}};
  const r123::Philox4x64::ctr_type counter = {{run_id, index, 0, 0}};
  const r123::Philox4x64::ctr_type out = generator(counter, key);
  // Centred in its 2^-53 bin so neither 0 nor 1 can occur (inverse CDFs are infinite there).
  return (static_cast<double>(out[0] >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace storesep::sweep
