#include "engine/loads/source_doublet_body.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SVD>

#include "engine/loads/source_doublet_kernels.hpp"

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMaxSingularities = 3000;
constexpr int kNodes = BodyStations::kNodesPerPanel;

void CheckParams(const SourceDoubletParams& p) {
  std::string issue;
  if (!(p.first_singularity_fraction > 0.0 && p.first_singularity_fraction < 0.5)) {
    issue = "first_singularity_fraction: must be in (0, 0.5)";
  } else if (!(p.spacing_fraction >= 0.05 && p.spacing_fraction <= 4.0)) {
    issue = "spacing_fraction: must be in [0.05, 4]";
  } else if (p.control_points_per_interval < 1) {
    issue = "control_points_per_interval: must be >= 1";
  } else if (!(p.base_extension_radii >= 0.0)) {
    issue = "base_extension_radii: must be >= 0";
  }
  if (!issue.empty()) throw std::invalid_argument("source-doublet parameters: " + issue);
}

double ModelRadius(const flow::AxisymmetricShape& shape, double x) {
  return x <= shape.length_m ? shape.radius_m(std::max(x, 0.0)) : shape.radius_m(shape.length_m);
}
double ModelSlope(const flow::AxisymmetricShape& shape, double x) { return x < shape.length_m ? shape.slope(x) : 0.0; }

struct Pseudoinverse {
  Eigen::MatrixXd matrix;
  double condition = 0.0;
};

// Pseudo-inverse of A with equilibrated columns (their scales differ by orders of magnitude
// between the tip and the cylinder), by SVD.
Pseudoinverse EquilibratedPseudoinverse(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd scale = a.colwise().norm().cwiseInverse().transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a * scale.asDiagonal(), Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double cutoff = sigma(0) * 1e-13;
  Eigen::VectorXd inverse_sigma = sigma;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) inverse_sigma(i) = sigma(i) > cutoff ? 1.0 / sigma(i) : 0.0;
  Pseudoinverse out;
  out.matrix = scale.asDiagonal() * svd.matrixV() * inverse_sigma.asDiagonal() * svd.matrixU().transpose();
  out.condition = sigma(0) / sigma(sigma.size() - 1);
  return out;
}

// Least squares min |A mu - b| subject to sum(mu) = d, as mu = P b + p d: the constraint is
// eliminated through a null-space basis of the (equilibrated) constraint row.
struct ConstrainedSolution {
  Eigen::MatrixXd gain;   // P
  Eigen::VectorXd offset; // p
  double condition = 0.0;
};
ConstrainedSolution SumConstrainedLeastSquares(const Eigen::MatrixXd& a) {
  const Eigen::Index n = a.cols();
  const Eigen::VectorXd scale = a.colwise().norm().cwiseInverse().transpose();
  const Eigen::MatrixXd a_scaled = a * scale.asDiagonal();
  const Eigen::VectorXd c = scale;  // sum(mu) = sum(scale .* nu)
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(c);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd null_basis = q.rightCols(n - 1);
  const Pseudoinverse reduced = EquilibratedPseudoinverse(a_scaled * null_basis);
  ConstrainedSolution out;
  const Eigen::MatrixXd p_nu = null_basis * reduced.matrix;
  out.gain = scale.asDiagonal() * p_nu;
  const Eigen::VectorXd nu0 = c / c.squaredNorm();
  out.offset = scale.asDiagonal() * (nu0 - p_nu * (a_scaled * nu0));
  out.condition = reduced.condition;
  return out;
}

// Weights of the 4-point Lagrange interpolant through nodes t at point x.
std::array<double, kNodes> LagrangeWeights(const double* t, double x) {
  std::array<double, kNodes> w{};
  for (int j = 0; j < kNodes; ++j) {
    double v = 1.0;
    for (int m = 0; m < kNodes; ++m) {
      if (m != j) v *= (x - t[m]) / (t[j] - t[m]);
    }
    w[j] = v;
  }
  return w;
}

flow::AxisymmetricShape ShapeOf(const geometry::BodyProfile& body) {
  flow::AxisymmetricShape shape;
  shape.length_m = body.Length();
  shape.base = body.Base();
  shape.radius_m = [&body](double x) { return body.Radius(std::clamp(x, 0.0, body.Length())); };
  shape.slope = [&body](double x) { return body.Slope(std::clamp(x, 0.0, body.Length())); };
  return shape;
}

// The stations must be Gauss panels over this very body (plus the base and separation samples).
void CheckStationsBelongTo(const flow::AxisymmetricShape& shape, const BodyStations& st) {
  const double length = shape.length_m;
  if (!(length > 0.0) || !shape.radius_m || !shape.slope || st.node_count % kNodes != 0 || st.node_count == 0 ||
      st.size() != st.node_count + 2 || std::abs(st.length_m - length) > 1e-9 * length) {
    throw std::invalid_argument("SourceDoubletBody: the stations do not belong to this body");
  }
}

// Where the axial singularities sit, and how the body ends.
struct SingularityLayout {
  std::vector<double> xi;      // stations (m), nose to tail
  double last_spacing = 0.0;   // the spacing the rule gives at the last station (m)
  bool open = false;           // open base: continued by a cylinder and closed by a wake doublet
  double r_base = 0.0;         // base radius (m); 0 when closed
};

// Singularity stations: geometric growth along a pointed nose, then proportional to the radius.
SingularityLayout PlaceSingularities(const flow::AxisymmetricShape& shape, const SourceDoubletParams& params) {
  const double length = shape.length_m;
  SingularityLayout layout;
  layout.open = shape.base == geometry::BaseKind::kOpen && shape.radius_m(length) > 0.0;
  layout.r_base = layout.open ? shape.radius_m(length) : 0.0;
  double r_max = 0.0;
  for (int i = 0; i <= 2000; ++i) r_max = std::max(r_max, shape.radius_m(length * i / 2000.0));

  const double first = params.first_singularity_fraction * length;
  const double x_end = layout.open ? length + params.base_extension_radii * layout.r_base : length - first;
  const double min_spacing = 1e-4 * std::max(r_max, first);
  std::vector<double>& xi = layout.xi;
  xi.push_back(first);
  for (;;) {
    const double x = xi.back();
    const double h = std::max(params.spacing_fraction * ModelRadius(shape, x), min_spacing);
    layout.last_spacing = h;
    if (x + h > x_end) {
      if (x_end - x > 0.5 * h) xi.push_back(x_end);
      break;
    }
    xi.push_back(x + h);
    if (static_cast<int>(xi.size()) > kMaxSingularities) {
      throw std::invalid_argument("SourceDoubletBody: over 3000 singularities; raise spacing_fraction");
    }
  }
  return layout;
}

// Control points inside each singularity interval (and one interval past the last for an open
// base, where the wake doublet starts).
std::vector<double> PlaceControlPoints(const flow::AxisymmetricShape& shape, const SingularityLayout& layout,
                                       int per_interval) {
  const std::vector<double>& xi = layout.xi;
  std::vector<double> xc;
  const int m = per_interval;
  const auto add_interval = [&](double lo, double hi) {
    for (int k = 0; k < m; ++k) xc.push_back(lo + (hi - lo) * (k + 0.5) / m);
  };
  // A blunt end cap (radius at the end singularity above its distance from the tip: a half
  // angle over 45 deg) carries tangency too, since the loading there depends on its stagnation
  // region. A pointed tip does not: the flow about its cap ahead of the first singularity
  // cannot be matched (residuals ~1) and the misfit would spread along the nose.
  const auto blunt = [&](double x_sing, double x_tip) { return ModelRadius(shape, x_sing) > std::abs(x_sing - x_tip); };
  if (blunt(xi.front(), 0.0)) add_interval(0.0, xi.front());
  for (std::size_t i = 0; i + 1 < xi.size(); ++i) add_interval(xi[i], xi[i + 1]);
  if (layout.open) {
    add_interval(xi.back(), xi.back() + layout.last_spacing);
  } else if (blunt(xi.back(), shape.length_m)) {
    add_interval(xi.back(), shape.length_m);
  }
  return xc;
}

// Tangency rows on the unit normal (n_x, n_r) = (-R', 1) / sqrt(1 + R'^2): the normal velocity
// at each control point per unit strength of each source and each doublet (the wake doublet last).
struct TangencyRows {
  Eigen::MatrixXd source, doublet;
  Eigen::VectorXd n_x, n_r;
};

TangencyRows CalcTangencyRows(const flow::AxisymmetricShape& shape, const SingularityLayout& layout,
                              const std::vector<double>& xc, double wake_start_m) {
  const std::vector<double>& xi = layout.xi;
  const auto n_sing = static_cast<Eigen::Index>(xi.size());
  const auto n_c = static_cast<Eigen::Index>(xc.size());
  const Eigen::Index n_doublet = n_sing + (layout.open ? 1 : 0);
  TangencyRows rows{Eigen::MatrixXd(n_c, n_sing), Eigen::MatrixXd(n_c, n_doublet), Eigen::VectorXd(n_c),
                    Eigen::VectorXd(n_c)};
  for (Eigen::Index c = 0; c < n_c; ++c) {
    const double x = xc[c];
    const double r = ModelRadius(shape, x);
    const double slope = ModelSlope(shape, x);
    rows.n_r(c) = 1.0 / std::hypot(1.0, slope);
    rows.n_x(c) = -slope * rows.n_r(c);
    for (Eigen::Index i = 0; i < n_sing; ++i) {
      const AxialRadialVelocity s = PointSourceVelocity(x, r, xi[i]);
      const AxialRadialVelocity d = PointDoubletVelocity(x, r, xi[i]);
      rows.source(c, i) = s.u_x * rows.n_x(c) + s.u_r * rows.n_r(c);
      rows.doublet(c, i) = d.u_x * rows.n_x(c) + d.u_r * rows.n_r(c);
    }
    if (layout.open) {
      const AxialRadialVelocity t = SemiInfiniteLineDoubletVelocity(x, r, wake_start_m);
      rows.doublet(c, n_sing) = t.u_x * rows.n_x(c) + t.u_r * rows.n_r(c);
    }
  }
  return rows;
}

// Station samples to control points: the 4-point interpolant of the panel that holds the
// point; beyond the base the base sample.
Eigen::MatrixXd StationsToControlPoints(const BodyStations& st, const std::vector<double>& xc, double length) {
  const auto n_c = static_cast<Eigen::Index>(xc.size());
  const Eigen::Index panels = st.node_count / kNodes;
  Eigen::MatrixXd to_control = Eigen::MatrixXd::Zero(n_c, st.size());
  for (Eigen::Index c = 0; c < n_c; ++c) {
    if (xc[c] >= length) {
      to_control(c, st.BaseIndex()) = 1.0;
      continue;
    }
    Eigen::Index p = 0;
    while (p + 1 < panels && xc[c] > 0.5 * (st.x_m((p + 1) * kNodes - 1) + st.x_m((p + 1) * kNodes))) ++p;
    const auto w = LagrangeWeights(st.x_m.data() + p * kNodes, xc[c]);
    for (int j = 0; j < kNodes; ++j) to_control(c, p * kNodes + j) = w[j];
  }
  return to_control;
}

// Strengths per station sample (the prefactored solves) and their diagnostics.
struct SingularityGains {
  Eigen::MatrixXd source, doublet;
  double source_condition = 0.0, doublet_condition = 0.0, doublet_residual = 0.0;
};

SingularityGains FactorGains(const TangencyRows& rows, const Eigen::MatrixXd& to_control, const SingularityLayout& layout,
                             Eigen::Index base_index) {
  SingularityGains gains;
  // Sources: A mu = U R' n_r = -U n_x; sum = pi r_base^2 U(base) (0 when closed, III-18).
  const ConstrainedSolution sources = SumConstrainedLeastSquares(rows.source);
  gains.source = sources.gain * (-rows.n_x).asDiagonal() * to_control;
  if (layout.open) gains.source.col(base_index) += kPi * layout.r_base * layout.r_base * sources.offset;
  gains.source_condition = sources.condition;
  // Vertical doublets: A mu = -W n_r (III-27 on the unit normal); horizontal ones are the same.
  const Pseudoinverse doublets = EquilibratedPseudoinverse(rows.doublet);
  gains.doublet = doublets.matrix * (-rows.n_r).asDiagonal() * to_control;
  gains.doublet_condition = doublets.condition;
  const Eigen::VectorXd unit_mu = gains.doublet * Eigen::VectorXd::Ones(to_control.cols());
  gains.doublet_residual =
      std::sqrt((rows.doublet * unit_mu + rows.n_r).squaredNorm() / static_cast<double>(rows.n_r.size()));
  return gains;
}

// Axial and radial surface velocity at the slender-region nodes per unit strength of each
// singularity (the wake doublet last).
struct SurfaceInfluence {
  Eigen::MatrixXd source_ux, source_ur, doublet_ux, doublet_ur;
};

SurfaceInfluence CalcSurfaceInfluence(const BodyStations& st, const SingularityLayout& layout, double wake_start_m) {
  const std::vector<double>& xi = layout.xi;
  const auto n_sing = static_cast<Eigen::Index>(xi.size());
  const Eigen::Index n_doublet = n_sing + (layout.open ? 1 : 0);
  const Eigen::Index ns = st.slender_node_count;
  SurfaceInfluence out{Eigen::MatrixXd(ns, n_sing), Eigen::MatrixXd(ns, n_sing), Eigen::MatrixXd(ns, n_doublet),
                       Eigen::MatrixXd(ns, n_doublet)};
  for (Eigen::Index j = 0; j < ns; ++j) {
    const double x = st.x_m(j), r = st.radius_m(j);
    for (Eigen::Index i = 0; i < n_sing; ++i) {
      const AxialRadialVelocity s = PointSourceVelocity(x, r, xi[i]);
      const AxialRadialVelocity d = PointDoubletVelocity(x, r, xi[i]);
      out.source_ux(j, i) = s.u_x;
      out.source_ur(j, i) = s.u_r;
      out.doublet_ux(j, i) = d.u_x;
      out.doublet_ur(j, i) = d.u_r;
    }
    if (layout.open) {
      const AxialRadialVelocity t = SemiInfiniteLineDoubletVelocity(x, r, wake_start_m);
      out.doublet_ux(j, n_sing) = t.u_x;
      out.doublet_ur(j, n_sing) = t.u_r;
    }
  }
  return out;
}

// Panel-interpolant derivative weights (as ComputeLoadDistribution) for the buoyancy term: row
// panel + i holds the weights of the panel's 4 samples in the derivative at its node i.
Eigen::MatrixXd PanelDerivativeWeights(const BodyStations& st) {
  Eigen::MatrixXd weights(st.node_count, kNodes);
  for (Eigen::Index panel = 0; panel < st.node_count; panel += kNodes) {
    const double* t = st.x_m.data() + panel;
    for (int i = 0; i < kNodes; ++i) {
      for (int j = 0; j < kNodes; ++j) {
        double weight;
        if (i == j) {
          weight = 0.0;
          for (int k = 0; k < kNodes; ++k) {
            if (k != i) weight += 1.0 / (t[i] - t[k]);
          }
        } else {
          weight = 1.0 / (t[j] - t[i]);
          for (int k = 0; k < kNodes; ++k) {
            if (k != i && k != j) weight *= (t[i] - t[k]) / (t[j] - t[k]);
          }
        }
        weights(panel + i, j) = weight;
      }
    }
  }
  return weights;
}

}  // namespace

SourceDoubletBody::SourceDoubletBody(const geometry::BodyProfile& body, const BodyStations& stations,
                                     const SourceDoubletParams& params)
    : stations_(stations) {
  Build(ShapeOf(body), params);
}

SourceDoubletBody::SourceDoubletBody(const flow::AxisymmetricShape& shape, const BodyStations& stations,
                                     const SourceDoubletParams& params)
    : stations_(stations) {
  Build(shape, params);
}

void SourceDoubletBody::Build(const flow::AxisymmetricShape& shape, const SourceDoubletParams& params) {
  CheckParams(params);
  CheckStationsBelongTo(shape, stations_);
  const SingularityLayout layout = PlaceSingularities(shape, params);
  stations_xi_m_ = Eigen::Map<const Eigen::VectorXd>(layout.xi.data(), static_cast<Eigen::Index>(layout.xi.size()));
  wake_start_m_ = layout.open ? layout.xi.back() + 0.5 * layout.last_spacing : std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> xc = PlaceControlPoints(shape, layout, params.control_points_per_interval);
  control_x_m_ = Eigen::Map<const Eigen::VectorXd>(xc.data(), static_cast<Eigen::Index>(xc.size()));

  const TangencyRows rows = CalcTangencyRows(shape, layout, xc, wake_start_m_);
  SingularityGains gains = FactorGains(rows, StationsToControlPoints(stations_, xc, shape.length_m), layout,
                                       stations_.BaseIndex());
  source_gain_ = std::move(gains.source);
  doublet_gain_ = std::move(gains.doublet);
  source_condition_ = gains.source_condition;
  doublet_condition_ = gains.doublet_condition;
  doublet_residual_ = gains.doublet_residual;

  SurfaceInfluence influence = CalcSurfaceInfluence(stations_, layout, wake_start_m_);
  source_ux_ = std::move(influence.source_ux);
  source_ur_ = std::move(influence.source_ur);
  doublet_ux_ = std::move(influence.doublet_ux);
  doublet_ur_ = std::move(influence.doublet_ur);
  derivative_weights_ = PanelDerivativeWeights(stations_);
}

SourceDoubletWorkspace SourceDoubletBody::MakeWorkspace() const {
  SourceDoubletWorkspace ws;
  const Eigen::Index ns = stations_.slender_node_count;
  ws.u_star.resize(stations_.size());
  ws.source.resize(source_gain_.rows());
  ws.doublet_w.resize(doublet_gain_.rows());
  ws.doublet_v.resize(doublet_gain_.rows());
  for (Eigen::VectorXd* v : {&ws.u_xs, &ws.u_rs, &ws.d_x, &ws.d_r, &ws.e_x, &ws.e_r}) v->resize(ns);
  return ws;
}

void SourceDoubletBody::SolveSingularities(const AxialVelocities& velocities, const Eigen::ArrayXd* u_star,
                                           SourceDoubletWorkspace& ws) const {
  if (u_star != nullptr && u_star->size() == stations_.size()) {
    ws.u_star = u_star->matrix();
  } else {
    ws.u_star = (1.0 - velocities.v_star.square() - velocities.w_star.square()).max(0.0).sqrt().matrix();
  }
  // The per-evaluation solve: prefactored (pseudo-inverse) gains times the samples.
  ws.source.noalias() = source_gain_ * ws.u_star;
  ws.doublet_w.noalias() = doublet_gain_ * velocities.w_star.matrix();
  ws.doublet_v.noalias() = doublet_gain_ * velocities.v_star.matrix();
  ws.u_xs.noalias() = source_ux_ * ws.source;
  ws.u_rs.noalias() = source_ur_ * ws.source;
  ws.d_x.noalias() = doublet_ux_ * ws.doublet_w;
  ws.d_r.noalias() = doublet_ur_ * ws.doublet_w;
  ws.e_x.noalias() = doublet_ux_ * ws.doublet_v;
  ws.e_r.noalias() = doublet_ur_ * ws.doublet_v;
}

BodyLoadBreakdown SourceDoubletBody::ComputeLoads(const AxialVelocities& velocities, const ReferenceGeometry& reference,
                                                  double crossflow_drag_coefficient,
                                                  SourceDoubletWorkspace& workspace) const {
  return ComputeLoads(velocities, Eigen::ArrayXd(), reference, crossflow_drag_coefficient, workspace);
}

BodyLoadBreakdown SourceDoubletBody::ComputeLoads(const AxialVelocities& velocities, const Eigen::ArrayXd& u_star,
                                                  const ReferenceGeometry& reference,
                                                  double crossflow_drag_coefficient,
                                                  SourceDoubletWorkspace& ws) const {
  SolveSingularities(velocities, &u_star, ws);
  const BodyStations& st = stations_;
  const Eigen::ArrayXd& v = velocities.v_star;
  const Eigen::ArrayXd& w = velocities.w_star;
  const double x_m = reference.moment_center_m;

  // App. III (III-30 reduced as in the header), lever arm to where the normal meets the axis.
  double cn = 0.0, cy = 0.0, cm = 0.0, cnn = 0.0;
  for (Eigen::Index j = 0; j < st.slender_node_count; ++j) {
    const double r = st.radius_m(j);
    const double axial = ws.u_star(j) + ws.u_xs(j);
    const double normal = r * (axial * ws.d_x(j) + ws.u_rs(j) * (w(j) + ws.d_r(j)));
    const double side = r * (axial * ws.e_x(j) + ws.u_rs(j) * (v(j) + ws.e_r(j)));
    const double lever = x_m - (st.x_m(j) + r * st.slope(j));
    cn += st.weight_m(j) * normal;
    cy += st.weight_m(j) * side;
    cm += st.weight_m(j) * normal * lever;
    cnn += st.weight_m(j) * side * lever;
  }

  // Buoyancy (eq 42-45) and viscous crossflow (eq 51-55) exactly as ComputeBodyLoads.
  double by_n = 0.0, by_y = 0.0, bm_n = 0.0, bm_y = 0.0, cf_n = 0.0, cf_y = 0.0, cfm_n = 0.0, cfm_y = 0.0;
  const Eigen::Index base = st.BaseIndex();
  const double a_base2 = st.radius_m(base) * st.radius_m(base);
  for (Eigen::Index j = 0; j < st.node_count; ++j) {
    const double a = st.radius_m(j), da = st.slope(j), weight = st.weight_m(j);
    const double lever = x_m - st.x_m(j);
    by_n -= weight * 2.0 * a * da * w(j);
    by_y -= weight * 2.0 * a * da * v(j);
    bm_n -= weight * (2.0 * lever * a * da - a * a) * w(j);
    bm_y -= weight * (2.0 * lever * a * da - a * a) * v(j);
    if (j >= st.slender_node_count) {
      const double f = weight * a * std::hypot(v(j), w(j));
      cf_n += f * w(j);
      cf_y += f * v(j);
      cfm_n += f * w(j) * lever;
      cfm_y += f * v(j) * lever;
    }
  }
  by_n += a_base2 * w(base);
  by_y += a_base2 * v(base);
  bm_n += (x_m - st.length_m) * a_base2 * w(base);
  bm_y += (x_m - st.length_m) * a_base2 * v(base);

  const double potential = 2.0 * kPi / reference.area_m2;
  const double viscous = 2.0 * crossflow_drag_coefficient / reference.area_m2;
  const double l_r = reference.length_m;
  BodyLoadBreakdown loads;
  loads.buoyancy = {potential * by_n, potential * by_y, potential * bm_n / l_r, potential * bm_y / l_r, 0.0};
  loads.slender_body = {potential * cn, potential * cy, potential * cm / l_r, potential * cnn / l_r, 0.0};
  loads.crossflow = {viscous * cf_n, viscous * cf_y, viscous * cfm_n / l_r, viscous * cfm_y / l_r, 0.0};
  return loads;
}

void SourceDoubletBody::ComputeDistribution(const AxialVelocities& velocities, const Eigen::ArrayXd& u_star,
                                            const ReferenceGeometry& reference, double crossflow_drag_coefficient,
                                            SourceDoubletWorkspace& ws, LoadDistribution& out) const {
  SolveSingularities(velocities, &u_star, ws);
  const BodyStations& st = stations_;
  const Eigen::Index n = st.node_count;
  if (out.x_m.size() != n) {
    out.x_m.resize(n);
    out.dCN_dx_per_m.resize(n);
    out.dCY_dx_per_m.resize(n);
  }
  const Eigen::ArrayXd& v = velocities.v_star;
  const Eigen::ArrayXd& w = velocities.w_star;
  const double potential = 2.0 * kPi / reference.area_m2;
  const double viscous = 2.0 * crossflow_drag_coefficient / reference.area_m2;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index panel = (j / kNodes) * kNodes;
    double dv = 0.0, dw = 0.0;
    for (int k = 0; k < kNodes; ++k) {
      dv += derivative_weights_(j, k) * v(panel + k);
      dw += derivative_weights_(j, k) * w(panel + k);
    }
    const double a = st.radius_m(j);
    double dcn = potential * a * a * dw;  // buoyancy, eq 42
    double dcy = potential * a * a * dv;  // eq 43
    if (j < st.slender_node_count) {
      const double axial = ws.u_star(j) + ws.u_xs(j);
      dcn += potential * a * (axial * ws.d_x(j) + ws.u_rs(j) * (w(j) + ws.d_r(j)));
      dcy += potential * a * (axial * ws.e_x(j) + ws.u_rs(j) * (v(j) + ws.e_r(j)));
    } else {
      const double speed = std::hypot(v(j), w(j));
      dcn += viscous * a * speed * w(j);  // eq 51
      dcy += viscous * a * speed * v(j);  // eq 52
    }
    out.x_m(j) = st.x_m(j);
    out.dCN_dx_per_m(j) = dcn;
    out.dCY_dx_per_m(j) = dcy;
  }
}

}  // namespace storesep::loads
