#pragma once
// atan2 of a whole packet (field_packets.hpp) in vector instructions: the source-strip kernel's
// solid angle needs one per lane, and the scalar libm call per lane was 15 % of a trajectory's
// time. Accurate to a few units in the last place (tests/flow/packet_atan2_test.cpp checks it
// against long-double atan2l), not bit-equal to libm.
//
// Thread safety: pure function.

#include <numbers>

#include "engine/flow/field_packets.hpp"

namespace storesep::flow {

/// atan2(y, x) lane by lane, in [-pi, pi]. atan2(+-0, x < 0) gives +pi for either zero and
/// atan2(0, 0) gives 0 (libm: the sign of the zero picks the branch); no other difference beyond
/// rounding. Non-finite inputs are not supported.
inline Packet PacketAtan2(const Packet& y, const Packet& x) {
  // Reduce to a = min(|x|, |y|) / max(|x|, |y|) in [0, 1], then a > 0.66 to (a - 1) / (a + 1) in
  // (-0.21, 0] about pi/4, where the rational approximation of atan t = t + t^3 P(t^2) / Q(t^2)
  // of the Cephes library (S. L. Moshier, atan.c; relative error ~1e-16 for |t| <= 0.66) holds.
  constexpr double kP0 = -8.750608600031904122785e-1, kP1 = -1.615753718733365076637e1,
                   kP2 = -7.500855792314704667340e1, kP3 = -1.228866684490136173410e2,
                   kP4 = -6.485021904942025371773e1;
  constexpr double kQ0 = 2.485846490142306297962e1, kQ1 = 1.650270098316988542046e2,
                   kQ2 = 4.328810604912902668951e2, kQ3 = 4.853903996359136964868e2,
                   kQ4 = 1.945506571482613964425e2;
  // pi/2 = kHalfPi + kHalfPiTail to twice double precision.
  constexpr double kHalfPi = std::numbers::pi / 2.0, kHalfPiTail = 6.123233995736765886130e-17;
  const Packet ax = x.abs(), ay = y.abs();
  const Packet high = ax.max(ay), low = ax.min(ay);
  const Packet a = SelectGreater(high, 0.0, low / high, 0.0);
  const Packet t = SelectGreater(a, 0.66, (a - 1.0) / (a + 1.0), a);
  const Packet z = t * t;
  const Packet p = (((kP0 * z + kP1) * z + kP2) * z + kP3) * z + kP4;
  const Packet q = ((((z + kQ0) * z + kQ1) * z + kQ2) * z + kQ3) * z + kQ4;
  const Packet atan_t = t + t * (z * p / q);
  // atan a, then atan(|y| / |x|) = pi/2 - atan a where |y| > |x|, then the quadrant of (x, y).
  Packet r = SelectGreater(a, 0.66, (0.5 * kHalfPi + atan_t) + 0.5 * kHalfPiTail, atan_t);
  r = SelectGreater(ay, ax, (kHalfPi - r) + kHalfPiTail, r);
  r = SelectGreater(0.0, x, (2.0 * kHalfPi - r) + 2.0 * kHalfPiTail, r);
  return SelectGreater(0.0, y, -r, r);
}

}  // namespace storesep::flow
