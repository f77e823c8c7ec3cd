#pragma once
// Closed triangle meshes (aircraft frame A, SI units) of the wing and pylons from the same
// descriptions the flow model uses (engine/geometry/wing_geometry.hpp): each section's upper and
// lower surfaces from its thickness envelope about the chord line, lofted between spanwise
// stations and capped at the ends. Thickness is laid off normal to the wing's reference plane
// (along ζ for the wing, η for a pylon), not to a dihedral panel: the difference is of order
// t (1 - cos Γ). Between sections the surface is the loft's triangles (chord error below
// 1e-4 c with the default 33 cosine-spaced points per side).

#include <utility>
#include <vector>

#include "engine/clearance/triangle_mesh_surface.hpp"
#include "engine/geometry/aircraft_description.hpp"
#include "engine/geometry/wing_geometry.hpp"

namespace storesep::clearance {

/// Section resolution of the clearance meshes.
struct LiftingSurfaceMeshing {
  int chordwise_points = 33;          ///< cosine-spaced, leading to trailing edge
  int spanwise_intervals_per_panel = 20;  ///< wing: at least this many per panel (more at breaks)
  int pylon_depth_intervals = 4;
};

/// Both wing panels (the right panel is the image of the left one), tip to tip; the chord plane
/// follows the incidence, twist and dihedral of WingSectionAt. Extra spanwise stations (e.g. the
/// pylon planes) can be given so the mesh has sections there.
TriangleMesh MakeWingMesh(const geometry::WingDescription& wing, const std::vector<double>& extra_y_m = {},
                          const LiftingSurfaceMeshing& meshing = {});

/// One pylon from its outline (geometry::MakePylonOutline), mirrored to the right panel if
/// `right_image`; its root cap lies inside the wing or fuselage.
TriangleMesh MakePylonMesh(const geometry::PylonOutline& outline, const geometry::ThicknessDistribution& thickness,
                           bool right_image, const LiftingSurfaceMeshing& meshing = {});

/// Lofts closed section loops of equal size into a closed mesh: quads between consecutive loops,
/// fans closing the first and last loops, oriented outwards.
TriangleMesh LoftClosedSections(const std::vector<std::vector<Vec3>>& loops_A);

/// A section loop in (x/c, half-thickness/c) coordinates: upper surface from the leading to the
/// trailing edge, then lower surface back; ends of zero thickness appear once.
std::vector<std::pair<double, double>> SectionLoop(const geometry::ThicknessDistribution& thickness, int chordwise_points);

}  // namespace storesep::clearance
