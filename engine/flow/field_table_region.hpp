#pragma once
// Boxes in the aircraft frame A (ξ forward, η right, ζ down). Where an AirframeFlow's table is
// laid out: the region the released store's sampling points can reach from carriage within a
// given time, as a fine grid around the carriage position (near the pylon, rack and wing) inside
// a coarse grid that reaches down and aft to where the store can be at that time.
//
// Thread safety: pure functions.

#include "engine/flow/field_table.hpp"
#include "engine/geometry/airframe_description.hpp"

namespace storesep::flow {

/// How a table is laid out, relative to the released store (its length L and largest radius r).
struct FieldTableOptions {
  /// Time the store spends in the table's region (the trajectory's end time, s).
  double reach_time_s = 1.0;
  /// Grid spacings in units of r: the fine grid around carriage, the coarse one further away.
  double fine_spacing_over_radius = 0.25;
  double coarse_spacing_over_radius = 1.0;
  /// A cell whose centre errs by more than this (per unit V∞, any component) is evaluated directly.
  double tolerance = 1e-4;
  /// A second table of the field without the pylons' horseshoes and thickness strips, over the
  /// fine grid's upper part (PylonFreeLayoutFor), for the points the first table refuses there:
  /// they take it plus the pylons' part evaluated directly (AirframeFlow::Velocity) instead of the
  /// whole direct field. False: those points are evaluated directly.
  bool pylon_free_table = true;
  bool operator==(const FieldTableOptions&) const = default;
};

/// The layout for `released_store` of `airframe` (finest grid first). Sizes:
/// - cross-section half-width 2.5 r around the store axis (fins of semispan up to 2.5 body radii,
///   rolling freely), plus L/2 in every direction for the store pitching or yawing about its middle;
/// - the store's centre moves down by at most (1.25 g) T²/2 + 10 m/s T (gravity with an
///   aerodynamic download of a quarter of its weight, an ejection of up to 10 m/s), aft by a quarter of
///   that and sideways by a tenth (drag and side force are smaller than weight);
/// - the fine grid covers the carriage position to L/4 + 2.5 r below the axis.
/// Points beyond both grids are simply evaluated directly, so these bounds trade speed, not accuracy.
/// Throws std::invalid_argument if the store, its type or its shape is missing.
FieldTableLayout FieldTableLayoutFor(const geometry::AirframeDescription& airframe, const std::string& released_store,
                                     const FieldTableOptions& options);

/// The layout of the pylon-free table (FieldTableOptions::pylon_free_table): one grid at the fine
/// grid's spacing over the fine grid's box from its top down to 2 r below the store's axis, where
/// the first table refuses the cells next to the pylon's lower trailing legs and strip edges (the
/// released store hangs there; a 1/d field 0.1-0.25 m away does not interpolate to 1e-4 V∞ at r/4).
/// Same preconditions as FieldTableLayoutFor.
FieldTableLayout PylonFreeLayoutFor(const geometry::AirframeDescription& airframe, const std::string& released_store,
                                    const FieldTableOptions& options);

}  // namespace storesep::flow
