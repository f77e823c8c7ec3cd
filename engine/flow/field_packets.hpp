#pragma once
// Incompressible frame I (frames.md): fixed-size packets of field points for the vectorised flow
// kernels (horseshoe vortices, source strips). Eight points per packet (four SSE2 or two AVX
// registers per component): Eigen's packet math vectorises sqrt, log, division and select at plain
// -O2, where GCC's auto-vectoriser would not (errno-setting sqrt, trapping division under select,
// very-cheap cost model).

#include <algorithm>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"

namespace storesep::flow {

inline constexpr Eigen::Index kPacketSize = 8;
using Packet = Eigen::Array<double, kPacketSize, 1>;

/// Field points of one packet and how many of its lanes are real.
struct PointPacket {
  Packet x, y, z;
  Eigen::Index count;
};

/// Points begin .. begin + kPacketSize of p; a tail packet repeats its first point so every lane
/// holds a valid field point (no division by zero in unused lanes).
inline PointPacket LoadPointPacket(const Vec3Batch& p, Eigen::Index begin) {
  PointPacket c;
  c.count = std::min(kPacketSize, p.size() - begin);
  if (c.count == kPacketSize) {
    c.x = p.x.segment<kPacketSize>(begin);
    c.y = p.y.segment<kPacketSize>(begin);
    c.z = p.z.segment<kPacketSize>(begin);
  } else {
    c.x.setConstant(p.x(begin));
    c.y.setConstant(p.y(begin));
    c.z.setConstant(p.z(begin));
    for (Eigen::Index k = 0; k < c.count; ++k) {
      c.x(k) = p.x(begin + k);
      c.y(k) = p.y(begin + k);
      c.z(k) = p.z(begin + k);
    }
  }
  return c;
}

}  // namespace storesep::flow
