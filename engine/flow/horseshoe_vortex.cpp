#include "engine/flow/horseshoe_vortex.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/flow/batch_sizes.hpp"
#include "engine/flow/field_packets.hpp"
#include "engine/flow/huge_pages.hpp"

namespace storesep::flow {
namespace {

constexpr double kInv4Pi = 0.25 / std::numbers::pi;
// Floors that turn 0/0 at a vertex or on a leg's line (possible only with r_c = 0) into 0
// without changing any representable non-degenerate result.
constexpr double kTinySquared = 1e-300;
constexpr double kTinyDenominator = 1e-300;

inline double Sqrt(double a) { return std::sqrt(a); }
inline double Max(double a, double b) { return std::max(a, b); }
inline double SelectPositive(double key, double if_positive, double otherwise) {
  return key > 0.0 ? if_positive : otherwise;
}
template <typename E>
[[gnu::always_inline]] inline Packet Sqrt(const Eigen::ArrayBase<E>& a) {
  return a.sqrt();
}
template <typename E>
inline Packet Max(const Eigen::ArrayBase<E>& a, double b) {
  return a.max(b);
}
inline Packet SelectPositive(const Packet& key, const Packet& if_positive, const Packet& otherwise) {
  return SelectGreater(key, 0.0, if_positive, otherwise);
}
inline Packet SelectPositive(const Packet& key, const Packet& if_positive, double otherwise) {
  return SelectGreater(key, 0.0, if_positive, otherwise);
}

// One horseshoe's geometry, hoisted out of the loop over field points.
struct LegGeometry {
  double ax, ay, az;  // p_start
  double bx, by, bz;  // p_end
  double r0x, r0y, r0z;
  double l2_squared;  // |p_end - p_start|^4
  double rc4;         // r_c^4
};

LegGeometry MakeLegGeometry(double ax, double ay, double az, double bx, double by, double bz, double core_radius_m) {
  LegGeometry g{ax, ay, az, bx, by, bz, bx - ax, by - ay, bz - az, 0.0, 0.0};
  const double l2 = g.r0x * g.r0x + g.r0y * g.r0y + g.r0z * g.r0z;
  g.l2_squared = l2 * l2;
  const double rc2 = core_radius_m * core_radius_m;
  g.rc4 = rc2 * rc2;
  return g;
}

// Semi-infinite leg from a vertex to x = -inf, field point at d from the vertex, |d| = n:
// singular law (0, d_z, -d_y) (1 - d_x/n) / h^2, h^2 = d_y^2 + d_z^2. Ahead of the vertex
// (d_x > 0) 1 - d_x/n cancels, so it is rewritten exactly as h^2 / (n (n + d_x)); behind, the
// direct form (n - d_x) / n has no cancellation. The core replaces h^2 by sqrt(h^4 + r_c^4). One
// division for both forms and the core (divisions and square roots bound this kernel); the floor
// on the denominator keeps 0/0 on a leg's line (r_c = 0) at 0 after the multiplication by d.
// Always inlined: as a call it kept its packets in memory and took 17 % of a trajectory's time.
template <typename T>
[[gnu::always_inline]] inline T TrailingFactor(const T& dx, const T& dy, const T& dz, const T& n, double rc4) {
  const T h2 = dy * dy + dz * dz;
  const T core = Max(Sqrt(h2 * h2 + rc4), kTinyDenominator);
  const T numerator = SelectPositive(dx, h2, n - dx);
  const T denominator = Max(n * SelectPositive(dx, n + dx, 1.0) * core, kTinyDenominator);
  return numerator / denominator;
}

// Velocity per unit circulation times 4 pi (the report's F) of one horseshoe at (px, py, pz).
template <typename T>
inline void HorseshoeF(const LegGeometry& g, const T& px, const T& py, const T& pz, T& fx, T& fy, T& fz) {
  const T r1x = px - g.ax, r1y = py - g.ay, r1z = pz - g.az;
  const T r2x = px - g.bx, r2y = py - g.by, r2z = pz - g.bz;
  const T n1 = Sqrt(Max(r1x * r1x + r1y * r1y + r1z * r1z, kTinySquared));
  const T n2 = Sqrt(Max(r2x * r2x + r2y * r2y + r2z * r2z, kTinySquared));

  // Bound leg: (r1 x r2) / |r1 x r2|^2 r0 . (r1/|r1| - r2/|r2|); |r1 x r2|^2 = L^2 h^2 and the
  // core turns L^2 h^2 into sqrt(|r1 x r2|^4 + L^4 r_c^4). The projection's two divisions and the
  // core's are one: (r0.r1 |r2| - r0.r2 |r1|) / (|r1| |r2| core).
  const T cx = r1y * r2z - r1z * r2y;
  const T cy = r1z * r2x - r1x * r2z;
  const T cz = r1x * r2y - r1y * r2x;
  const T c2 = cx * cx + cy * cy + cz * cz;
  const T along1 = g.r0x * r1x + g.r0y * r1y + g.r0z * r1z;
  const T along2 = g.r0x * r2x + g.r0y * r2y + g.r0z * r2z;
  const T core = Max(Sqrt(c2 * c2 + g.l2_squared * g.rc4), kTinyDenominator);
  const T bound = (along1 * n2 - along2 * n1) / Max(n1 * n2 * core, kTinyDenominator);

  // Trailing legs: leaving p_end (+) and arriving at p_start (-).
  const T trail_end = TrailingFactor(r2x, r2y, r2z, n2, g.rc4);
  const T trail_start = TrailingFactor(r1x, r1y, r1z, n1, g.rc4);

  fx = bound * cx;
  fy = bound * cy + trail_end * r2z - trail_start * r1z;
  fz = bound * cz - trail_end * r2y + trail_start * r1y;
}

// Per-unit-circulation velocity of horseshoe g and (optionally) its image at one packet.
// The image of a horseshoe, traversed for symmetric lift, induces v_image(p) = M v(M p) with
// M = diag(1, -1, 1) (reflection is improper, the reversed sense restores the sign).
inline void ChunkVelocity(const LegGeometry& g, const PointPacket& p, Symmetry symmetry, Packet& vx, Packet& vy,
                          Packet& vz) {
  HorseshoeF<Packet>(g, p.x, p.y, p.z, vx, vy, vz);
  if (symmetry == Symmetry::kWithRightPanelImage) {
    Packet ix, iy, iz;
    const Packet my = -p.y;
    HorseshoeF<Packet>(g, p.x, my, p.z, ix, iy, iz);
    vx += ix;
    vy -= iy;
    vz += iz;
  } else if (symmetry == Symmetry::kWithAntisymmetricRightPanelImage) {
    Packet ix, iy, iz;
    const Packet my = -p.y;
    HorseshoeF<Packet>(g, p.x, my, p.z, ix, iy, iz);
    vx -= ix;
    vy += iy;
    vz -= iz;
  }
}

LegGeometry GeometryOf(const HorseshoeSet& set, Eigen::Index j) {
  return MakeLegGeometry(set.start_x(j), set.start_y(j), set.start_z(j), set.end_x(j), set.end_y(j), set.end_z(j),
                         set.core_radius_m(j));
}

LegGeometry GeometryOf(const Horseshoe& h) {
  return MakeLegGeometry(h.p_start_I.x(), h.p_start_I.y(), h.p_start_I.z(), h.p_end_I.x(), h.p_end_I.y(),
                         h.p_end_I.z(), h.core_radius_m);
}

}  // namespace

double ChordalSweepFromPlanformSweep(double planform_sweep_rad, double dihedral_rad) {
  return std::atan(std::tan(planform_sweep_rad) * std::cos(dihedral_rad));
}

Horseshoe MakeReportHorseshoe(const Vec3& p_center_I, double half_span_m, double sweep_rad, double dihedral_rad,
                              double core_radius_m) {
  const Vec3 half_leg = half_span_m * Vec3(std::tan(sweep_rad), std::cos(dihedral_rad), std::sin(dihedral_rad));
  return Horseshoe{p_center_I - half_leg, p_center_I + half_leg, core_radius_m};
}

Horseshoe RightPanelImage(const Horseshoe& horseshoe) {
  const auto mirror = [](const Vec3& p) { return Vec3(p.x(), -p.y(), p.z()); };
  return Horseshoe{mirror(horseshoe.p_end_I), mirror(horseshoe.p_start_I), horseshoe.core_radius_m};
}

Vec3 CalcReportInfluenceFunctions(const Vec3& p_rel_I, double half_span_m, double sweep_rad, double dihedral_rad) {
  // Transcribed term by term from report eq 10-12.
  const double x = p_rel_I.x(), y = p_rel_I.y(), z = p_rel_I.z(), s = half_span_m;
  const double cpsi = std::cos(sweep_rad), spsi = std::sin(sweep_rad), tpsi = std::tan(sweep_rad);
  const double cphi = std::cos(dihedral_rad), sphi = std::sin(dihedral_rad);
  const double xp = x + s * tpsi, yp = y + s * cphi, zp = z + s * sphi;  // from the outboard end
  const double xm = x - s * tpsi, ym = y - s * cphi, zm = z - s * sphi;  // from the inboard end
  const double rp = std::sqrt(xp * xp + yp * yp + zp * zp);
  const double rm = std::sqrt(xm * xm + ym * ym + zm * zm);
  const double denominator =
      std::pow(x * cpsi - (y * cphi + z * sphi) * spsi, 2) + std::pow(z * cphi - y * sphi, 2);
  const double braces = (xp * spsi + yp * cpsi * cphi + zp * cpsi * sphi) / rp -
                        (xm * spsi + ym * cpsi * cphi + zm * cpsi * sphi) / rm;
  const double trail_m = 1.0 - xm / rm;
  const double trail_p = 1.0 - xp / rp;
  const double dm = ym * ym + zm * zm;
  const double dp = yp * yp + zp * zp;
  const double f_u = (z * cphi - y * sphi) * cpsi / denominator * braces;
  const double f_v = (-z * spsi + x * cpsi * sphi) / denominator * braces + zm / dm * trail_m - zp / dp * trail_p;
  const double f_w = (-x * cpsi * cphi + y * spsi) / denominator * braces - ym / dm * trail_m + yp / dp * trail_p;
  return {f_u, f_v, f_w};
}

Vec3 CalcHorseshoeVelocityPerUnitCirculation(const Horseshoe& horseshoe, const Vec3& p_field_I) {
  double fx = 0.0, fy = 0.0, fz = 0.0;
  HorseshoeF<double>(GeometryOf(horseshoe), p_field_I.x(), p_field_I.y(), p_field_I.z(), fx, fy, fz);
  return kInv4Pi * Vec3(fx, fy, fz);
}

double CalcNormalWashPerUnitCirculation(const Horseshoe& horseshoe, const Vec3& p_control_I,
                                        const Vec3& n_control_I, Symmetry symmetry) {
  Vec3 v = CalcHorseshoeVelocityPerUnitCirculation(horseshoe, p_control_I);
  if (symmetry == Symmetry::kWithRightPanelImage) {
    v += CalcHorseshoeVelocityPerUnitCirculation(RightPanelImage(horseshoe), p_control_I);
  } else if (symmetry == Symmetry::kWithAntisymmetricRightPanelImage) {
    v -= CalcHorseshoeVelocityPerUnitCirculation(RightPanelImage(horseshoe), p_control_I);
  }
  return n_control_I.dot(v);
}

HorseshoeSet::HorseshoeSet(std::span<const Horseshoe> horseshoes) {
  const auto n = static_cast<Eigen::Index>(horseshoes.size());
  for (Eigen::ArrayXd* a : {&start_x, &start_y, &start_z, &end_x, &end_y, &end_z, &core_radius_m}) a->resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Horseshoe& h = horseshoes[static_cast<std::size_t>(j)];
    start_x(j) = h.p_start_I.x();
    start_y(j) = h.p_start_I.y();
    start_z(j) = h.p_start_I.z();
    end_x(j) = h.p_end_I.x();
    end_y(j) = h.p_end_I.y();
    end_z(j) = h.p_end_I.z();
    core_radius_m(j) = h.core_radius_m;
  }
}

Horseshoe HorseshoeSet::operator()(Eigen::Index j) const {
  return Horseshoe{Vec3(start_x(j), start_y(j), start_z(j)), Vec3(end_x(j), end_y(j), end_z(j)), core_radius_m(j)};
}

void AddHorseshoeVelocity(const HorseshoeSet& horseshoes, const Eigen::Ref<const Eigen::ArrayXd>& circulation_m2_s,
                          const Vec3Batch& p_field_I, Symmetry symmetry, Vec3Batch& v_field_I) {
  RequireEqualSizes("AddHorseshoeVelocity", "circulation_m2_s", circulation_m2_s.size(), "horseshoes", horseshoes.size());
  RequireEqualSizes("AddHorseshoeVelocity", "v_field_I", v_field_I.size(), "p_field_I", p_field_I.size());
  for (Eigen::Index begin = 0; begin < p_field_I.size(); begin += kPacketSize) {
    const PointPacket p = LoadPointPacket(p_field_I, begin);
    Packet sum_x = Packet::Zero(), sum_y = Packet::Zero(), sum_z = Packet::Zero();
    for (Eigen::Index j = 0; j < horseshoes.size(); ++j) {
      Packet vx, vy, vz;
      ChunkVelocity(GeometryOf(horseshoes, j), p, symmetry, vx, vy, vz);
      const double scale = kInv4Pi * circulation_m2_s(j);
      sum_x += scale * vx;
      sum_y += scale * vy;
      sum_z += scale * vz;
    }
    for (Eigen::Index k = 0; k < p.count; ++k) {
      v_field_I.x(begin + k) += sum_x(k);
      v_field_I.y(begin + k) += sum_y(k);
      v_field_I.z(begin + k) += sum_z(k);
    }
  }
}

void AddHorseshoeVelocity(const HorseshoeSet& horseshoes, const Eigen::Ref<const Eigen::ArrayXd>& circulation_m2_s,
                          const Eigen::Ref<const Eigen::ArrayXd>& image_circulation_m2_s, const Vec3Batch& p_field_I,
                          Vec3Batch& v_field_I) {
  RequireEqualSizes("AddHorseshoeVelocity", "circulation_m2_s", circulation_m2_s.size(), "horseshoes", horseshoes.size());
  RequireEqualSizes("AddHorseshoeVelocity", "image_circulation_m2_s", image_circulation_m2_s.size(), "horseshoes",
                    horseshoes.size());
  RequireEqualSizes("AddHorseshoeVelocity", "v_field_I", v_field_I.size(), "p_field_I", p_field_I.size());
  for (Eigen::Index begin = 0; begin < p_field_I.size(); begin += kPacketSize) {
    const PointPacket p = LoadPointPacket(p_field_I, begin);
    const Packet my = -p.y;
    Packet sum_x = Packet::Zero(), sum_y = Packet::Zero(), sum_z = Packet::Zero();
    for (Eigen::Index j = 0; j < horseshoes.size(); ++j) {
      const LegGeometry g = GeometryOf(horseshoes, j);
      Packet vx, vy, vz, ix, iy, iz;
      HorseshoeF<Packet>(g, p.x, p.y, p.z, vx, vy, vz);
      // v_image(p) = M v(M p), M = diag(1, -1, 1) (ChunkVelocity).
      HorseshoeF<Packet>(g, p.x, my, p.z, ix, iy, iz);
      const double scale = kInv4Pi * circulation_m2_s(j), image_scale = kInv4Pi * image_circulation_m2_s(j);
      sum_x += scale * vx + image_scale * ix;
      sum_y += scale * vy - image_scale * iy;
      sum_z += scale * vz + image_scale * iz;
    }
    for (Eigen::Index k = 0; k < p.count; ++k) {
      v_field_I.x(begin + k) += sum_x(k);
      v_field_I.y(begin + k) += sum_y(k);
      v_field_I.z(begin + k) += sum_z(k);
    }
  }
}

Eigen::MatrixXd CalcNormalWashMatrix(const HorseshoeSet& horseshoes, const Vec3Batch& p_control_I,
                                     const Vec3Batch& n_control_I, Symmetry symmetry) {
  RequireEqualSizes("CalcNormalWashMatrix", "n_control_I", n_control_I.size(), "p_control_I", p_control_I.size());
  Eigen::MatrixXd matrix(p_control_I.size(), horseshoes.size());
  for (Eigen::Index begin = 0; begin < p_control_I.size(); begin += kPacketSize) {
    const PointPacket p = LoadPointPacket(p_control_I, begin);
    const PointPacket n = LoadPointPacket(n_control_I, begin);
    for (Eigen::Index j = 0; j < horseshoes.size(); ++j) {
      Packet vx, vy, vz;
      ChunkVelocity(GeometryOf(horseshoes, j), p, symmetry, vx, vy, vz);
      const Packet wash = kInv4Pi * (n.x * vx + n.y * vy + n.z * vz);
      for (Eigen::Index k = 0; k < p.count; ++k) matrix(begin + k, j) = wash(k);
    }
  }
  return matrix;
}

// Flattened: HorseshoeF, called twice per pair here, was otherwise kept out of line with its
// packets passed through memory (perf: a fifth of this function's time).
[[gnu::flatten]] void CalcMirroredNormalWashMatrices(const HorseshoeSet& horseshoes, const Vec3Batch& p_control_I,
                                                     const Vec3Batch& n_control_I, Eigen::MatrixXd& symmetric,
                                                     Eigen::MatrixXd* antisymmetric) {
  RequireEqualSizes("CalcMirroredNormalWashMatrices", "n_control_I", n_control_I.size(), "p_control_I",
                    p_control_I.size());
  const Eigen::Index rows = p_control_I.size(), columns = horseshoes.size();
  symmetric.resize(rows, columns);
  AdviseHugePages(symmetric);
  if (antisymmetric) {
    antisymmetric->resize(rows, columns);
    AdviseHugePages(*antisymmetric);
  }
  for (Eigen::Index begin = 0; begin < rows; begin += kPacketSize) {
    const PointPacket p = LoadPointPacket(p_control_I, begin);
    const PointPacket n = LoadPointPacket(n_control_I, begin);
    const Packet my = -p.y;
    // Column-major: a full packet of control points is kPacketSize contiguous rows of column j.
    const bool full = p.count == kPacketSize;
    for (Eigen::Index j = 0; j < columns; ++j) {
      const LegGeometry g = GeometryOf(horseshoes, j);
      Packet vx, vy, vz, ix, iy, iz;
      HorseshoeF<Packet>(g, p.x, p.y, p.z, vx, vy, vz);
      HorseshoeF<Packet>(g, p.x, my, p.z, ix, iy, iz);
      // The image's normal wash: the mirrored normal (n_eta -> -n_eta) on the velocity at the mirrored point.
      const Packet self = kInv4Pi * (n.x * vx + n.y * vy + n.z * vz);
      const Packet image = kInv4Pi * (n.x * ix - n.y * iy + n.z * iz);
      const Packet sum = self + image;
      double* s_column = symmetric.col(j).data() + begin;
      if (full) {
        Packet::Map(s_column) = sum;
      } else {
        for (Eigen::Index k = 0; k < p.count; ++k) s_column[k] = sum(k);
      }
      if (!antisymmetric) continue;
      const Packet difference = self - image;
      double* a_column = antisymmetric->col(j).data() + begin;
      if (full) {
        Packet::Map(a_column) = difference;
      } else {
        for (Eigen::Index k = 0; k < p.count; ++k) a_column[k] = difference(k);
      }
    }
  }
}

}  // namespace storesep::flow
