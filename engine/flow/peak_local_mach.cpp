#include "engine/flow/peak_local_mach.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "engine/flow/wing_pylon_layout.hpp"
#include "engine/flow/wing_pylon_thickness.hpp"
#include "engine/geometry/wing_geometry.hpp"

namespace storesep::flow {
namespace {

// A body of revolution present in the flow: its surface is sampled, and other samples inside it
// are left out.
struct Body {
  std::string label;
  std::shared_ptr<const geometry::BodyProfile> profile;
  geometry::BodyPlacement placement;
};

// One mean-surface or body point: the flow is evaluated once there, and the speed formed on each
// side (+-gamma/2 along the chord for a lifting surface, one side for a body).
struct Sample {
  int surface = 0;
  Vec3 p_A;
  Vec3 n_A;                   // unit surface normal
  Vec3 e_aft_A = Vec3::Zero();  // unit chord direction, leading to trailing edge (lifting surfaces)
  double half_gamma = 0.0;    // gamma / (2 V): half the local vortex-sheet strength
  bool lifting = false;
  double a = 0.0, b = 0.0;    // x/c and span fraction, or s/L and meridian (deg)
  // The strip centre just ahead of kLeadingEdgeExclusion: not a candidate itself, but with the next
  // centre aft (partner) it gives the speed at exactly that chord fraction by linear interpolation.
  bool bracket_only = false;
  int partner = -1;
};

// Chordwise vortex-sheet strength gamma / V (physical) of one lattice column or row from its
// panels' physical circulations Gamma_k / V (m). The cumulative circulation C(theta) = int_0^x gamma
// is known at the panel edges (each horseshoe carries its panel's share, exactly so for the 1/4-3/4
// rule on a flat plate) and is smooth in the Glauert angle theta (x/c = (1 - cos theta)/2) even at
// the leading edge, where gamma ~ 1/sqrt(x): a flat plate has C ~ theta + sin theta. So dC/dtheta
// is the derivative of the cubic through the four panel edges nearest the sample (fewer with fewer
// panels), and gamma = dC/dtheta * 2 / (c sin theta). Aft of the last panel's mid-angle, where
// sin theta -> 0 and the cubic need not vanish as the Kutta condition does, the last panel's mean
// Gamma / dx is used.
class ChordwiseSheet {
 public:
  ChordwiseSheet(const std::vector<double>& gamma_m, double chord_m) : chord_m_(chord_m) {
    const auto n = gamma_m.size();
    edge_theta_.push_back(0.0);
    cumulative_.push_back(0.0);
    for (std::size_t k = 0; k < n; ++k) {
      edge_theta_.push_back(ThetaOf(static_cast<double>(k + 1) / static_cast<double>(n)));
      cumulative_.push_back(cumulative_.back() + gamma_m[k]);
    }
    if (n) {
      last_mid_theta_ = 0.5 * (edge_theta_[n - 1] + edge_theta_[n]);
      last_mean_ = gamma_m.back() / (chord_m / static_cast<double>(n));
    }
  }

  double StrengthAt(double chord_fraction) const {
    if (edge_theta_.size() < 2) return 0.0;
    const double theta = ThetaOf(chord_fraction);
    if (theta > last_mid_theta_) return last_mean_;
    const std::size_t points = std::min<std::size_t>(4, edge_theta_.size());
    std::size_t first = 0;
    while (first + points < edge_theta_.size() && edge_theta_[first + points / 2] < theta) ++first;
    // Derivative of the Lagrange interpolant through edges first .. first + points - 1.
    double slope = 0.0;
    for (std::size_t i = first; i < first + points; ++i) {
      double derivative = 0.0;
      for (std::size_t m = first; m < first + points; ++m) {
        if (m == i) continue;
        double term = 1.0 / (edge_theta_[i] - edge_theta_[m]);
        for (std::size_t l = first; l < first + points; ++l) {
          if (l != i && l != m) term *= (theta - edge_theta_[l]) / (edge_theta_[i] - edge_theta_[l]);
        }
        derivative += term;
      }
      slope += cumulative_[i] * derivative;
    }
    return slope * 2.0 / (chord_m_ * std::sin(theta));
  }

 private:
  static double ThetaOf(double f) { return std::acos(std::clamp(1.0 - 2.0 * f, -1.0, 1.0)); }
  double chord_m_;
  std::vector<double> edge_theta_, cumulative_;
  double last_mid_theta_ = 0.0, last_mean_ = 0.0;
};

// Chord fractions sampled on a column or row: the strip centres aft of the exclusion limit, led by
// the one just ahead of it (flagged), so that the speed at exactly the limit can be interpolated
// between the two centres that bracket it. Only strip centres: the strip strengths jump at every
// strip edge, so the in-plane velocity is log-singular at the edges and a point at a fixed chord
// fraction (a lattice panel centre, say) can lie arbitrarily close to one as the strips are refined.
struct ChordSample {
  double f;
  bool bracket_only;
};
std::vector<ChordSample> ChordSamples(const std::vector<double>& strip_edges) {
  std::vector<ChordSample> samples;
  for (std::size_t j = 0; j + 1 < strip_edges.size(); ++j) {
    const double centre = 0.5 * (strip_edges[j] + strip_edges[j + 1]);
    if (centre >= kLeadingEdgeExclusion) {
      samples.push_back({centre, false});
    } else if (j + 2 < strip_edges.size() && 0.5 * (strip_edges[j + 1] + strip_edges[j + 2]) >= kLeadingEdgeExclusion) {
      samples.push_back({centre, true});
    }
  }
  return samples;
}

Vec3 MirrorEta(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }

bool InsideBody(const Body& body, const Vec3& p_A) {
  const Vec3 axis = body.placement.AftAxis_A();
  const Vec3 d = p_A - body.placement.p_A_nose_A;
  const double s = d.dot(axis);
  if (s <= 0.0 || s >= body.profile->Length()) return false;
  return (d - s * axis).norm() < body.profile->Radius(s) * (1.0 - 1e-9);
}

class SampleSet {
 public:
  explicit SampleSet(std::vector<Body> bodies) : bodies_(std::move(bodies)) {}

  int Surface(const std::string& name) {
    names_.push_back(name);
    return static_cast<int>(names_.size()) - 1;
  }
  // Keeps a sample unless it lies inside a body other than `own_body`; returns its index or -1.
  int Add(Sample sample, int own_body = -1) {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      if (static_cast<int>(i) != own_body && InsideBody(bodies_[i], sample.p_A)) return -1;
    }
    samples_.push_back(sample);
    return static_cast<int>(samples_.size()) - 1;
  }
  // Adds the samples of one chordwise line in order, linking a bracket sample to the next one.
  void AddChordLine(const std::vector<Sample>& line) {
    int bracket = -1;
    for (const Sample& sample : line) {
      const int index = Add(sample);
      if (bracket >= 0 && index >= 0) samples_[static_cast<std::size_t>(bracket)].partner = index;
      bracket = sample.bracket_only ? index : -1;
    }
  }
  const std::vector<Body>& Bodies() const { return bodies_; }
  const std::vector<Sample>& Samples() const { return samples_; }
  const std::string& Name(int surface) const { return names_[static_cast<std::size_t>(surface)]; }
  std::size_t SurfaceCount() const { return names_.size(); }

 private:
  std::vector<Body> bodies_;
  std::vector<std::string> names_;
  std::vector<Sample> samples_;
};

// The lattice columns of the left panel and their image, at the lattice's own spanwise stations.
// The right panel's samples take the image circulations (equal to the left ones unless the
// loading is asymmetric: sideslip, roll or yaw rate).
void AddWingSamples(const geometry::WingDescription& wing, const WingPylonLattice& lattice,
                    const Eigen::ArrayXd& circulation_I, const Eigen::ArrayXd& image_circulation_I, double beta,
                    const std::vector<double>& strip_edges, SampleSet& set) {
  const int surface = set.Surface("wing");
  const auto& edges = lattice.wing_column_edges_y_m;
  const int nc = lattice.wing_chordwise;
  const double s = lattice.semispan_m;
  for (std::size_t j = 0; j + 1 < edges.size(); ++j) {
    const double y_in = edges[j], y_out = edges[j + 1], y_mid = 0.5 * (y_in + y_out);
    const double chord = 0.5 * (geometry::WingSectionAt(wing, y_in).chord_m + geometry::WingSectionAt(wing, y_out).chord_m);
    std::vector<double> gamma(static_cast<std::size_t>(nc)), image_gamma(static_cast<std::size_t>(nc));
    for (int k = 0; k < nc; ++k) {
      gamma[static_cast<std::size_t>(k)] = circulation_I(static_cast<Eigen::Index>(j) * nc + k) / beta;
      image_gamma[static_cast<std::size_t>(k)] = image_circulation_I(static_cast<Eigen::Index>(j) * nc + k) / beta;
    }
    const ChordwiseSheet sheet(gamma, chord), image_sheet(image_gamma, chord);
    const Vec3 e_aft = (LeftWingChordPoint_A(wing, y_mid, 1.0) - LeftWingChordPoint_A(wing, y_mid, 0.0)).normalized();
    std::vector<Sample> left_line, right_line;
    for (const ChordSample& chord_sample : ChordSamples(strip_edges)) {
      const double f = chord_sample.f;
      const Vec3 e_span = (LeftWingChordPoint_A(wing, y_out, f) - LeftWingChordPoint_A(wing, y_in, f)).normalized();
      Sample left;
      left.surface = surface;
      left.p_A = LeftWingChordPoint_A(wing, y_mid, f);
      left.n_A = e_aft.cross(e_span).normalized();
      left.e_aft_A = e_aft;
      left.half_gamma = 0.5 * sheet.StrengthAt(f);
      left.lifting = true;
      left.a = f;
      left.b = -y_mid / s;
      left.bracket_only = chord_sample.bracket_only;
      Sample right = left;
      right.p_A = MirrorEta(left.p_A);
      right.n_A = MirrorEta(left.n_A);
      right.e_aft_A = MirrorEta(left.e_aft_A);
      right.b = y_mid / s;
      right.half_gamma = 0.5 * image_sheet.StrengthAt(f);
      left_line.push_back(left);
      right_line.push_back(right);
    }
    set.AddChordLine(left_line);
    set.AddChordLine(right_line);
  }
}

// One pylon's rows: gamma from its lattice rows (wing pylons) or none (fuselage pylons: no vortices).
void AddPylonSamples(const geometry::PylonOutline& outline, const std::vector<double>& row_edges, int chordwise,
                     const Eigen::ArrayXd* circulation_I, const Eigen::ArrayXd* image_circulation_I, int first_element,
                     double beta, bool with_image, const std::vector<double>& strip_edges, int surface, SampleSet& set) {
  const double height = outline.tip_zeta_m - outline.root_zeta_m;
  for (std::size_t j = 0; j + 1 < row_edges.size(); ++j) {
    const double z_mid = 0.5 * (row_edges[j] + row_edges[j + 1]);
    const double chord = outline.ChordAt(z_mid);
    std::vector<double> gamma(static_cast<std::size_t>(chordwise), 0.0), image_gamma = gamma;
    if (circulation_I) {
      for (int k = 0; k < chordwise; ++k) {
        const Eigen::Index e = first_element + static_cast<Eigen::Index>(j) * chordwise + k;
        gamma[static_cast<std::size_t>(k)] = (*circulation_I)(e) / beta;
        image_gamma[static_cast<std::size_t>(k)] = (*image_circulation_I)(e) / beta;
      }
    }
    const ChordwiseSheet sheet(gamma, chord), image_sheet(image_gamma, chord);
    std::vector<Sample> line, image_line;
    for (const ChordSample& chord_sample : ChordSamples(strip_edges)) {
      const double f = chord_sample.f;
      Sample sample;
      sample.surface = surface;
      sample.p_A = PylonChordPoint_A(outline, z_mid, f);
      sample.n_A = Vec3(0.0, 1.0, 0.0);
      sample.e_aft_A = Vec3(-1.0, 0.0, 0.0);
      sample.half_gamma = 0.5 * sheet.StrengthAt(f);
      sample.lifting = true;
      sample.a = f;
      sample.b = (z_mid - outline.root_zeta_m) / height;
      sample.bracket_only = chord_sample.bracket_only;
      line.push_back(sample);
      Sample image = sample;
      image.p_A = MirrorEta(sample.p_A);
      image.n_A = MirrorEta(sample.n_A);
      image.half_gamma = 0.5 * image_sheet.StrengthAt(f);
      image_line.push_back(image);
    }
    set.AddChordLine(line);
    if (with_image) set.AddChordLine(image_line);
  }
}

// Stations between the first and last where r >= r_max / 4, on meridians offset by half a step
// from the top so that none lies in a wing (horizontal) or pylon (vertical) plane.
void AddBodySamples(std::size_t body_index, const PeakLocalMachOptions& options, SampleSet& set) {
  const Body& body = set.Bodies()[body_index];
  const geometry::BodyProfile& profile = *body.profile;
  const double length = profile.Length(), r_limit = 0.25 * profile.MaxRadius();
  constexpr int kScan = 2000;
  double s_first = length, s_last = 0.0;
  for (int i = 0; i <= kScan; ++i) {
    const double s = length * i / kScan;
    if (profile.Radius(s) >= r_limit) {
      s_first = std::min(s_first, s);
      s_last = std::max(s_last, s);
    }
  }
  if (!(s_last > s_first)) return;
  const int surface = set.Surface(body.label);
  const Vec3 axis = body.placement.AftAxis_A();
  Vec3 up = axis.cross(Vec3::UnitY());
  if (up.norm() < 1e-6) up = Vec3::UnitZ().cross(axis);
  up.normalize();
  const Vec3 right = up.cross(axis).normalized();
  const int stations = std::max(options.body_stations, 1), meridians = std::max(options.body_meridians, 1);
  for (int i = 0; i < stations; ++i) {
    // Interval midpoints: never a body end or joint exactly, where a slope jumps.
    const double s = s_first + (s_last - s_first) * (i + 0.5) / stations;
    const double radius = profile.Radius(s), slope = profile.Slope(s);
    for (int m = 0; m < meridians; ++m) {
      const double meridian = 2.0 * std::numbers::pi * (m + 0.5) / meridians;
      const Vec3 radial = std::cos(meridian) * up + std::sin(meridian) * right;
      Sample sample;
      sample.surface = surface;
      sample.p_A = body.placement.AxisPoint_A(s) + radius * radial;
      sample.n_A = (radial - slope * axis).normalized();
      sample.a = s / length;
      sample.b = meridian * 180.0 / std::numbers::pi;
      set.Add(sample, static_cast<int>(body_index));
    }
  }
}

// A number with a fixed count of decimals (and a sign if asked), for location texts.
std::string Fixed(double value, int decimals, bool sign = false) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << (sign ? std::showpos : std::noshowpos) << value;
  return text.str();
}

std::string LocationOf(const Sample& sample, int side, bool is_wing) {
  if (!sample.lifting) {
    return "s/L " + Fixed(sample.a, 3) + ", meridian " + Fixed(sample.b, 1) + " deg from the top toward +eta";
  }
  // The side the speed increment faces.
  const Vec3 side_normal = side > 0 ? -sample.n_A : sample.n_A;
  if (is_wing) {
    return "x/c " + Fixed(sample.a, 3) + ", eta/s " + Fixed(sample.b, 3, true) + ", " +
           (side_normal.z() < 0.0 ? "upper" : "lower") + " surface";
  }
  return "x/c " + Fixed(sample.a, 3) + ", depth/height " + Fixed(sample.b, 3) + ", " +
         (side_normal.y() > 0.0 ? "+eta" : "-eta") + " side" + (sample.p_A.y() > 0.0 ? " (right image)" : "");
}

}  // namespace

double LocalMachNumber(double mach_inf, double speed_ratio) {
  if (mach_inf == 0.0) return 0.0;
  // a^2 / a_inf^2 = 1 + (gamma - 1)/2 M_inf^2 (1 - (q/V)^2); M_local = M_inf (q/V) / (a / a_inf).
  const double a2 = 1.0 + 0.5 * (kGammaAir - 1.0) * mach_inf * mach_inf * (1.0 - speed_ratio * speed_ratio);
  if (!(a2 > 0.0)) return std::numeric_limits<double>::infinity();
  return mach_inf * speed_ratio / std::sqrt(a2);
}

PeakLocalMach CalcPeakLocalMach(const geometry::AirframeDescription& airframe, const AirframeFlow& flow,
                                const PeakLocalMachOptions& options) {
  const AirframeFlowOptions& flow_options = flow.Options();
  std::vector<Body> bodies;
  const auto profile_of = [&](const std::string& shape) {
    return std::make_shared<const geometry::BodyProfile>(airframe.shapes.at(shape).profile);
  };
  std::shared_ptr<const geometry::BodyProfile> fuselage;
  if (airframe.fuselage) {
    fuselage = profile_of(airframe.fuselage->shape);
    bodies.push_back({"fuselage", fuselage, geometry::BodyPlacement{}});
  }
  for (const auto& rack : airframe.racks) bodies.push_back({"rack " + rack.name, profile_of(rack.shape), rack.placement});
  for (const auto& store : airframe.stores) {
    if (store.name == flow_options.released_store) continue;
    bodies.push_back({"store " + store.name, profile_of(airframe.store_types.at(store.type).shape), store.placement});
  }

  SampleSet set(bodies);
  const std::vector<double> strip_edges = ThicknessStripEdgeFractions(flow_options.wing_pylon.thickness.chordwise_strips);
  const auto& solution = flow.WingPylon().Solution();
  if (airframe.wing && solution) {
    const double beta = solution->Stretch().Beta();
    const Eigen::ArrayXd& circulation = flow.WingPylon().Circulation();
    const Eigen::ArrayXd& image_circulation = flow.WingPylon().ImageCirculation();
    AddWingSamples(*airframe.wing, solution->Lattice(), circulation, image_circulation, beta, strip_edges, set);
    for (const auto& rows : solution->Lattice().pylons) {
      const auto& pylon = airframe.pylons[static_cast<std::size_t>(rows.pylon)];
      AddPylonSamples(geometry::MakePylonOutline(pylon, &*airframe.wing, 0.0), rows.row_edges_zeta_m, rows.chordwise,
                      &circulation, &image_circulation, rows.first_element, beta, true, strip_edges,
                      set.Surface("pylon " + pylon.name), set);
    }
  }
  // Fuselage pylons carry thickness only; they stay when the wing is ignored (report 5.1).
  if (fuselage && flow.Includes(FlowComponent::kPylonThickness)) {
    for (const auto& pylon : airframe.pylons) {
      if (pylon.mount != geometry::PylonMount::kFuselage) continue;
      const double radius = fuselage->Radius(std::clamp(-pylon.center_xi_m, 0.0, fuselage->Length()));
      const geometry::PylonOutline outline = geometry::MakePylonOutline(pylon, nullptr, radius);
      AddPylonSamples(outline, LayOutPylonRowEdges(outline, pylon.lattice), 0, nullptr, nullptr, 0, 1.0, false, strip_edges,
                      set.Surface("pylon " + pylon.name), set);
    }
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) AddBodySamples(i, options, set);

  const std::vector<Sample>& samples = set.Samples();
  const auto n = static_cast<Eigen::Index>(samples.size());
  Vec3Batch p_A(n), u_A(n);
  for (Eigen::Index i = 0; i < n; ++i) p_A.Set(i, samples[static_cast<std::size_t>(i)].p_A);
  AirframeFlow::Workspace workspace;
  flow.DirectVelocity(p_A, u_A, workspace);  // the reference field, tabulated or not

  PeakLocalMach result;
  result.free_stream_mach = flow_options.mach;
  result.sample_points = static_cast<int>(n);
  std::vector<LocalMachPeak> per_surface(set.SurfaceCount());
  std::vector<bool> seen(set.SurfaceCount(), false);
  // The air's velocity relative to the aircraft, per unit V: V_inf = -(cos alpha cos beta, sin beta,
  // sin alpha cos beta) in A (frames.md), -(cos alpha, 0, sin alpha) bit for bit without sideslip.
  const double beta_s = flow_options.sideslip_rad;
  const Vec3 v_inf = beta_s == 0.0 ? Vec3(-std::cos(flow_options.alpha_rad), 0.0, -std::sin(flow_options.alpha_rad))
                                   : Vec3(-std::cos(flow_options.alpha_rad) * std::cos(beta_s), -std::sin(beta_s),
                                          -std::sin(flow_options.alpha_rad) * std::cos(beta_s));
  const auto speed_of = [&](std::size_t i, int side) {
    const Sample& sample = samples[i];
    const Vec3 total = v_inf + u_A(static_cast<Eigen::Index>(i));
    const Vec3 tangential = total - total.dot(sample.n_A) * sample.n_A;
    return (tangential + side * sample.half_gamma * sample.e_aft_A).norm();
  };
  const auto offer = [&](const Sample& sample, double speed, const Vec3& p, const std::string& location) {
    const auto surface = static_cast<std::size_t>(sample.surface);
    if (seen[surface] && speed <= per_surface[surface].speed_ratio) return;
    seen[surface] = true;
    per_surface[surface] = {set.Name(sample.surface), location, p, speed, LocalMachNumber(flow_options.mach, speed)};
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& sample = samples[i];
    for (int side : {+1, -1}) {
      if (!sample.lifting && side < 0) continue;
      const bool is_wing = set.Name(sample.surface) == "wing";
      if (!sample.bracket_only) {
        offer(sample, speed_of(i, side), sample.p_A, LocationOf(sample, side, is_wing));
        continue;
      }
      if (sample.partner < 0) continue;
      const auto j = static_cast<std::size_t>(sample.partner);
      const Sample& aft = samples[j];
      const double w = (kLeadingEdgeExclusion - sample.a) / (aft.a - sample.a);
      Sample at_limit = aft;
      at_limit.a = kLeadingEdgeExclusion;
      at_limit.p_A = (1.0 - w) * sample.p_A + w * aft.p_A;
      offer(at_limit, (1.0 - w) * speed_of(i, side) + w * speed_of(j, side), at_limit.p_A,
            LocationOf(at_limit, side, is_wing) + " (between the strip centres on either side)");
    }
  }
  for (std::size_t s = 0; s < per_surface.size(); ++s) {
    if (!seen[s]) continue;
    if (result.surfaces.empty() || per_surface[s].speed_ratio > result.peak.speed_ratio) result.peak = per_surface[s];
    result.surfaces.push_back(per_surface[s]);
  }
  return result;
}

}  // namespace storesep::flow
