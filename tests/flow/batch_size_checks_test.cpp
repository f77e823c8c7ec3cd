// The batched flow kernels reject mismatched batch sizes in every build type (they used to
// assert, which vanished in release and let a short batch be read or written past its end).

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/flow/horseshoe_vortex.hpp"
#include "engine/flow/source_strip.hpp"
#include "engine/flow/source_strip_field.hpp"
#include "engine/flow/wing_pylon_boundary.hpp"

namespace storesep::flow {
namespace {

// Runs `call` and returns the message of the std::invalid_argument it throws ("" if none).
template <typename Call>
std::string InvalidArgumentMessage(Call&& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

HorseshoeSet TwoHorseshoes() {
  const std::vector<Horseshoe> horseshoes = {{Vec3(0.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), 0.0},
                                             {Vec3(0.0, 1.0, 0.0), Vec3(0.0, 2.0, 0.0), 0.0}};
  return HorseshoeSet(horseshoes);
}

std::vector<SourceStrip> OneStrip() {
  return {{{Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), Vec3(1.0, 1.0, 0.0), Vec3(0.0, 1.0, 0.0)}, 1.0}};
}

TEST(BatchSizeChecks, HorseshoeVelocityNamesTheMismatchedBatch) {
  const HorseshoeSet horseshoes = TwoHorseshoes();
  const Vec3Batch p_field(3);
  Vec3Batch v_field(3), v_short(2);
  const Eigen::ArrayXd circulation = Eigen::ArrayXd::Ones(2), circulation_long = Eigen::ArrayXd::Ones(3);
  EXPECT_EQ(InvalidArgumentMessage([&] { AddHorseshoeVelocity(horseshoes, circulation, p_field, Symmetry::kNone, v_field); }), "");
  EXPECT_EQ(InvalidArgumentMessage([&] { AddHorseshoeVelocity(horseshoes, circulation_long, p_field, Symmetry::kNone, v_field); }),
            "AddHorseshoeVelocity: circulation_m2_s has size 3 but horseshoes has size 2; they must be equal");
  EXPECT_EQ(InvalidArgumentMessage([&] { AddHorseshoeVelocity(horseshoes, circulation, p_field, Symmetry::kNone, v_short); }),
            "AddHorseshoeVelocity: v_field_I has size 2 but p_field_I has size 3; they must be equal");
}

TEST(BatchSizeChecks, NormalWashMatrixNeedsOneNormalPerControlPoint) {
  const HorseshoeSet horseshoes = TwoHorseshoes();
  const Vec3Batch p_control(3), n_control(2);
  EXPECT_EQ(InvalidArgumentMessage([&] { CalcNormalWashMatrix(horseshoes, p_control, n_control, Symmetry::kNone); }),
            "CalcNormalWashMatrix: n_control_I has size 2 but p_control_I has size 3; they must be equal");
}

TEST(BatchSizeChecks, SourceStripVelocityNeedsOneVelocityPerFieldPoint) {
  const auto strips = OneStrip();
  const Vec3Batch p_field(4);
  Vec3Batch v_field(4), v_long(5);
  EXPECT_EQ(InvalidArgumentMessage([&] { AddSourceStripVelocity(strips, p_field, v_field); }), "");
  EXPECT_EQ(InvalidArgumentMessage([&] { AddSourceStripVelocity(strips, p_field, v_long); }),
            "AddSourceStripVelocity: v_field_I has size 5 but p_field_I has size 4; they must be equal");
}

TEST(BatchSizeChecks, SourceStripFieldChecksBothPaths) {
  const auto strips = OneStrip();
  const SourceStripField field(strips);
  const Vec3Batch p(4);
  Vec3Batch v(4), v_short(3);
  EXPECT_EQ(InvalidArgumentMessage([&] { field.AddVelocity(p, v); }), "");
  const std::string expected = "SourceStripField: v_I has size 3 but p_I has size 4; they must be equal";
  EXPECT_EQ(InvalidArgumentMessage([&] { field.AddVelocity(p, v_short); }), expected);
  EXPECT_EQ(InvalidArgumentMessage([&] { field.AddExactVelocity(p, v_short); }), expected);
}

TEST(BatchSizeChecks, BoundaryConditionsNeedOneExternalVelocityPerElement) {
  WingPylonLattice lattice;
  lattice.horseshoes.resize(2);
  lattice.elements.resize(2);
  lattice.control_points_I = Vec3Batch(2);
  lattice.normals_I = Vec3Batch(2);
  const MachStretch stretch(0.5);
  EXPECT_EQ(InvalidArgumentMessage([&] { AssembleBoundaryConditions(lattice, stretch, Vec3Batch(2)); }), "");
  EXPECT_EQ(InvalidArgumentMessage([&] { AssembleBoundaryConditions(lattice, stretch, Vec3Batch(1)); }),
            "AssembleBoundaryConditions: external_velocity_I has size 1 but the lattice has size 2; they must be equal");
}

}  // namespace
}  // namespace storesep::flow
