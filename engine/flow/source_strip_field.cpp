#include "engine/flow/source_strip_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "engine/flow/batch_sizes.hpp"
#include "engine/flow/field_packets.hpp"
#include "engine/flow/packet_atan2.hpp"
#include "engine/flow/source_strip_far_field.hpp"

namespace storesep::flow {
namespace {

constexpr double kInv4Pi = 0.25 / std::numbers::pi;
constexpr double kFourPi = 4.0 * std::numbers::pi;
// As in source_strip.cpp: relative distance from the plane below which a point is on the sheet.
constexpr double kOnPlaneTolerance = 1e-12;

}  // namespace

SourceStripField::SourceStripField(std::span<const SourceStrip> strips, const SourceStripFieldOptions& options)
    : options_(options) {
  if (!(options.far_field_relative_tolerance >= 0.0)) {
    throw std::invalid_argument("source strip field: the far-field tolerance must be >= 0");
  }
  if (options.far_field_points_per_direction < 1) {
    throw std::invalid_argument("source strip field: the far-field rule needs >= 1 point per direction");
  }
  if (options.far_field_points_per_direction > kMaxLevels) {
    throw std::invalid_argument("source strip field: at most 8 far-field points per direction");
  }
  const int levels = options.far_field_relative_tolerance > 0.0 ? options.far_field_points_per_direction : 0;
  std::vector<SourceStripFarFieldRule> rules;  // strip i, level l at i * levels + l
  Eigen::Index rule_points = 0;
  for (const SourceStrip& strip : strips) {
    if (levels == 0) break;
    for (SourceStripFarFieldRule& rule : MakeSourceStripFarFieldRules(strip, levels)) {
      rule_points += static_cast<Eigen::Index>(rule.points_I.size());
      rules.push_back(std::move(rule));
    }
  }
  for (Eigen::ArrayXd* a : {&rule_x_, &rule_y_, &rule_z_, &rule_q_}) a->resize(rule_points);

  Eigen::Index next = 0;
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const SourceStrip& strip = strips[i];
    const auto& q = strip.vertices_I;
    StripKernel k{};
    const Vec3 normal = (q[2] - q[0]).cross(q[3] - q[1]).normalized();
    double size = 0.0;
    for (int e = 0; e < 4; ++e) {
      k.qx[e] = q[e].x();
      k.qy[e] = q[e].y();
      k.qz[e] = q[e].z();
      const Vec3 edge = q[(e + 1) % 4] - q[e];
      k.length[e] = edge.norm();
      size = std::max(size, k.length[e]);
      const Vec3 outward = edge.cross(normal) / k.length[e];
      k.ox[e] = outward.x();
      k.oy[e] = outward.y();
      k.oz[e] = outward.z();
    }
    k.nx = normal.x();
    k.ny = normal.y();
    k.nz = normal.z();
    const Vec3 n1 = (q[1] - q[0]).cross(q[2] - q[0]), n2 = (q[2] - q[0]).cross(q[3] - q[0]);
    k.n1x = n1.x();
    k.n1y = n1.y();
    k.n1z = n1.z();
    k.n2x = n2.x();
    k.n2y = n2.y();
    k.n2z = n2.z();
    k.on_plane_height = kOnPlaneTolerance * size;
    k.strength_over_4pi = kInv4Pi * strip.strength_mps;
    const Vec3 center = 0.25 * (q[0] + q[1] + q[2] + q[3]);
    k.cx = center.x();
    k.cy = center.y();
    k.cz = center.z();
    k.levels = levels;
    for (int l = 0; l < levels; ++l) {
      const SourceStripFarFieldRule& rule = rules[i * static_cast<std::size_t>(levels) + static_cast<std::size_t>(l)];
      const double radius = rule.radius_m / FarFieldAcceptanceRatio(rule, options.far_field_relative_tolerance);
      k.acceptance_squared[l] = radius * radius;
      k.rule_begin[l] = next;
      for (std::size_t g = 0; g < rule.points_I.size(); ++g, ++next) {
        rule_x_(next) = rule.points_I[g].x();
        rule_y_(next) = rule.points_I[g].y();
        rule_z_(next) = rule.points_I[g].z();
        rule_q_(next) = k.strength_over_4pi * rule.weights_m2[g];
      }
      k.rule_end[l] = next;
    }
    kernels_.push_back(k);
  }
}

Vec3 SourceStripField::Center(Eigen::Index k) const {
  const StripKernel& s = kernels_[static_cast<std::size_t>(k)];
  return {s.cx, s.cy, s.cz};
}

double SourceStripField::AcceptanceRadius(Eigen::Index k) const {
  const StripKernel& s = kernels_[static_cast<std::size_t>(k)];
  return s.levels == 0 ? std::numeric_limits<double>::infinity() : std::sqrt(s.acceptance_squared[s.levels - 1]);
}

namespace {

// The exact sheet at one packet (source_strip.cpp: in-plane part sum_k L_k nu_k, L_k =
// ln((r_k + r_k1 + d_k) / (r_k + r_k1 - d_k)); normal part Omega n), times sigma / (4 pi).
// Omega is the two van Oosterom-Strackee triangles (q0 q1 q2) and (q0 q2 q3) summed as one
// argument: tan(Omega_i / 2) = -T_i / D_i, so Omega = -2 arg((D_1 + i T_1)(D_2 + i T_2)), one
// atan2 instead of two, in vector instructions (packet_atan2.hpp). |Omega| < 2 pi off the plane, so the argument is exact but for rounding
// right at +-pi (just off the sheet's interior), where the sign of h picks the branch.
template <typename Kernel>
inline void ExactSheetChunk(const Kernel& s, const PointPacket& p, Packet& vx, Packet& vy, Packet& vz) {
  Packet rx[4], ry[4], rz[4], rn[4];
  for (int e = 0; e < 4; ++e) {
    rx[e] = s.qx[e] - p.x;
    ry[e] = s.qy[e] - p.y;
    rz[e] = s.qz[e] - p.z;
    rn[e] = (rx[e] * rx[e] + ry[e] * ry[e] + rz[e] * rz[e]).sqrt();
  }
  vx.setZero();
  vy.setZero();
  vz.setZero();
  for (int e = 0; e < 4; ++e) {
    const Packet sum = rn[e] + rn[(e + 1) % 4];
    const Packet line = ((sum + s.length[e]) / (sum - s.length[e])).log();
    vx += line * s.ox[e];
    vy += line * s.oy[e];
    vz += line * s.oz[e];
  }
  const auto dot = [&](int a, int b) { return rx[a] * rx[b] + ry[a] * ry[b] + rz[a] * rz[b]; };
  // r_a . (r_b x r_c) = r_0 . ((q_b - q_0) x (q_c - q_0)) for triangles that share q_0.
  const Packet t1 = rx[0] * s.n1x + ry[0] * s.n1y + rz[0] * s.n1z;
  const Packet t2 = rx[0] * s.n2x + ry[0] * s.n2y + rz[0] * s.n2z;
  const Packet d02 = dot(0, 2);
  const Packet d1 = rn[0] * rn[1] * rn[2] + dot(0, 1) * rn[2] + d02 * rn[1] + dot(1, 2) * rn[0];
  const Packet d2 = rn[0] * rn[2] * rn[3] + d02 * rn[3] + dot(0, 3) * rn[2] + dot(2, 3) * rn[0];
  const Packet re = d1 * d2 - t1 * t2;
  const Packet im = d1 * t2 + t1 * d2;
  const Packet height = -(rx[0] * s.nx + ry[0] * s.ny + rz[0] * s.nz);
  Packet omega = -2.0 * PacketAtan2(im, re);
  omega = SelectGreater(0.0, omega * height, omega + SelectGreater(height, 0.0, Packet::Constant(kFourPi), -kFourPi), omega);
  omega = SelectGreater(height.abs(), s.on_plane_height, omega, 0.0);
  vx = s.strength_over_4pi * (vx + omega * s.nx);
  vy = s.strength_over_4pi * (vy + omega * s.ny);
  vz = s.strength_over_4pi * (vz + omega * s.nz);
}

}  // namespace

namespace {

// Points per block of the far-field path: its per-point sums and level lists live on the stack.
constexpr Eigen::Index kBlockPackets = 8;
constexpr Eigen::Index kBlockPoints = kBlockPackets * kPacketSize;

// One far-field rule at one packet: sum_g q_g (p - g) / |p - g|^3 over the rule's Gauss points.
inline void RuleChunk(const double* gx_m, const double* gy_m, const double* gz_m, const double* q, Eigen::Index begin,
                      Eigen::Index end, const PointPacket& p, Packet& fx, Packet& fy, Packet& fz) {
  fx.setZero();
  fy.setZero();
  fz.setZero();
  for (Eigen::Index g = begin; g < end; ++g) {
    const Packet gx = p.x - gx_m[g], gy = p.y - gy_m[g], gz = p.z - gz_m[g];
    const Packet r2 = gx * gx + gy * gy + gz * gz;
    const Packet weight = q[g] / (r2 * r2.sqrt());
    fx += weight * gx;
    fy += weight * gy;
    fz += weight * gz;
  }
}

// The points `index[0 .. count)` of the block at `block_begin` as one packet; unused lanes repeat
// the first point (as LoadPointPacket's tail does).
inline PointPacket GatherPointPacket(const Vec3Batch& p, Eigen::Index block_begin, const int* index, Eigen::Index count) {
  PointPacket c;
  c.count = count;
  for (Eigen::Index k = 0; k < kPacketSize; ++k) {
    const Eigen::Index i = block_begin + index[k < count ? k : 0];
    c.x(k) = p.x(i);
    c.y(k) = p.y(i);
    c.z(k) = p.z(i);
  }
  return c;
}

}  // namespace

template <bool kUseFarField>
void SourceStripField::Add(const Vec3Batch& p_I, Vec3Batch& v_I) const {
  RequireEqualSizes("SourceStripField", "v_I", v_I.size(), "p_I", p_I.size());
  // Per block of points, strip by strip: each point takes the cheapest rule whose acceptance radius
  // it clears (level s.levels: none, the exact sheet), so its velocity does not depend on the rest
  // of its batch. A packet whose points all take one level is evaluated as loaded; the points of
  // mixed packets are regrouped by level into packets of their own, so no lane computes a rule it
  // does not use (the old per-packet loop evaluated every level between a packet's lowest and
  // highest). Each point's sum over strips runs in strip order with the same lane arithmetic, so
  // the grouping changes no bit of it.
  alignas(64) double sum_x[kBlockPoints], sum_y[kBlockPoints], sum_z[kBlockPoints];
  int level_points[kMaxLevels + 1][kBlockPoints];  // block-local point indices per level
  Eigen::Index level_count[kMaxLevels + 1];
  PointPacket packets[kBlockPackets];
  const auto add_packet = [&](Eigen::Index offset, const Packet& fx, const Packet& fy, const Packet& fz) {
    Eigen::Map<Packet, Eigen::Aligned64>(sum_x + offset) += fx;
    Eigen::Map<Packet, Eigen::Aligned64>(sum_y + offset) += fy;
    Eigen::Map<Packet, Eigen::Aligned64>(sum_z + offset) += fz;
  };
  for (Eigen::Index block = 0; block < p_I.size(); block += kBlockPoints) {
    const Eigen::Index block_size = std::min(kBlockPoints, p_I.size() - block);
    const Eigen::Index packet_count = (block_size + kPacketSize - 1) / kPacketSize;
    for (Eigen::Index j = 0; j < packet_count; ++j) packets[j] = LoadPointPacket(p_I, block + j * kPacketSize);
    std::fill_n(sum_x, kBlockPoints, 0.0);
    std::fill_n(sum_y, kBlockPoints, 0.0);
    std::fill_n(sum_z, kBlockPoints, 0.0);
    for (const StripKernel& s : kernels_) {
      Packet fx, fy, fz;
      const auto evaluate = [&](int level, const PointPacket& p) {
        if (level < s.levels) {
          RuleChunk(rule_x_.data(), rule_y_.data(), rule_z_.data(), rule_q_.data(), s.rule_begin[level],
                    s.rule_end[level], p, fx, fy, fz);
        } else {
          ExactSheetChunk(s, p, fx, fy, fz);
        }
      };
      if (!kUseFarField || s.levels == 0) {
        for (Eigen::Index j = 0; j < packet_count; ++j) {
          ExactSheetChunk(s, packets[j], fx, fy, fz);
          add_packet(j * kPacketSize, fx, fy, fz);
        }
        continue;
      }
      std::fill_n(level_count, s.levels + 1, Eigen::Index{0});
      for (Eigen::Index j = 0; j < packet_count; ++j) {
        const PointPacket& p = packets[j];
        const Packet dx = p.x - s.cx, dy = p.y - s.cy, dz = p.z - s.cz;
        const Packet d2 = dx * dx + dy * dy + dz * dz;
        Packet lane_level = Packet::Constant(s.levels);
        for (int level = s.levels - 1; level >= 0; --level) {
          lane_level = SelectGreater(d2, s.acceptance_squared[level], Packet::Constant(level), lane_level);
        }
        const auto lanes = lane_level.head(p.count);
        if (lanes.minCoeff() == lanes.maxCoeff()) {
          evaluate(static_cast<int>(lane_level(0)), p);
          add_packet(j * kPacketSize, fx, fy, fz);
          continue;
        }
        for (Eigen::Index k = 0; k < p.count; ++k) {
          const auto level = static_cast<int>(lane_level(k));
          level_points[level][level_count[level]++] = static_cast<int>(j * kPacketSize + k);
        }
      }
      for (int level = 0; level <= s.levels; ++level) {
        for (Eigen::Index begin = 0; begin < level_count[level]; begin += kPacketSize) {
          const int* index = level_points[level] + begin;
          const Eigen::Index count = std::min(kPacketSize, level_count[level] - begin);
          evaluate(level, GatherPointPacket(p_I, block, index, count));
          for (Eigen::Index k = 0; k < count; ++k) {
            sum_x[index[k]] += fx(k);
            sum_y[index[k]] += fy(k);
            sum_z[index[k]] += fz(k);
          }
        }
      }
    }
    for (Eigen::Index k = 0; k < block_size; ++k) {
      v_I.x(block + k) += sum_x[k];
      v_I.y(block + k) += sum_y[k];
      v_I.z(block + k) += sum_z[k];
    }
  }
}

void SourceStripField::AddVelocity(const Vec3Batch& p_I, Vec3Batch& v_I) const { Add<true>(p_I, v_I); }

void SourceStripField::AddExactVelocity(const Vec3Batch& p_I, Vec3Batch& v_I) const { Add<false>(p_I, v_I); }

}  // namespace storesep::flow
