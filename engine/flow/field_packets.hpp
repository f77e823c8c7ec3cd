#pragma once
// Incompressible frame I (frames.md): fixed-size packets of field points for the vectorised flow
// kernels (horseshoe vortices, source strips). Eight points per packet (four SSE2 or two AVX
// registers per component): Eigen's packet math vectorises sqrt, log and division at plain -O2,
// where GCC's auto-vectoriser would not (errno-setting sqrt, trapping division under select,
// very-cheap cost model). Eigen 3.4's Array::select is not vectorised (it compares and blends one
// coefficient at a time): the kernels select with SelectGreater below.

#include <algorithm>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"

namespace storesep::flow {

inline constexpr Eigen::Index kPacketSize = 8;
using Packet = Eigen::Array<double, kPacketSize, 1>;

/// Lane by lane `a > b ? if_true : if_false` (as (a > b).select(if_true, if_false); a NaN compares
/// false) in vector compares and blends, on whatever native packet Eigen uses for double.
inline Packet SelectGreater(const Packet& a, const Packet& b, const Packet& if_true, const Packet& if_false) {
  using Native = Eigen::internal::packet_traits<double>::type;
  constexpr Eigen::Index kNative = Eigen::internal::packet_traits<double>::size;
  static_assert(kPacketSize % kNative == 0);
  namespace in = Eigen::internal;
  Packet out;
  for (Eigen::Index i = 0; i < kPacketSize; i += kNative) {
    const Native mask = in::pcmp_lt(in::ploadu<Native>(b.data() + i), in::ploadu<Native>(a.data() + i));
    in::pstoreu(out.data() + i,
                in::pselect(mask, in::ploadu<Native>(if_true.data() + i), in::ploadu<Native>(if_false.data() + i)));
  }
  return out;
}
inline Packet SelectGreater(const Packet& a, double b, const Packet& if_true, const Packet& if_false) {
  return SelectGreater(a, Packet::Constant(b), if_true, if_false);
}
inline Packet SelectGreater(const Packet& a, double b, const Packet& if_true, double if_false) {
  return SelectGreater(a, Packet::Constant(b), if_true, Packet::Constant(if_false));
}
inline Packet SelectGreater(double a, const Packet& b, const Packet& if_true, const Packet& if_false) {
  return SelectGreater(Packet::Constant(a), b, if_true, if_false);
}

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
