#pragma once
// Painting maps onto a Canvas: ground truth, belief map, frontiers, vehicles.
#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/world.hpp"
#include "coexplore/report/canvas.hpp"
#include "coexplore/team/plan_event.hpp"

namespace coex {

namespace colours {
inline constexpr Rgb kFrontierA{0.90, 0.10, 0.10};  // red
inline constexpr Rgb kFrontierB{0.98, 0.80, 0.05};  // yellow
inline constexpr Rgb kUgv{0.10, 0.25, 0.85};        // blue
inline constexpr Rgb kUav{0.85, 0.10, 0.10};        // red
inline constexpr Rgb kCorridor{0.10, 0.65, 0.20};   // green
}  // namespace colours

/// The k-th vehicle of a kind (from 0): UGVs blue, UAVs red (k = 0: colours::kUgv, kUav), then
/// other shades of each.
Rgb vehicle_colour(VehicleKind kind, int k);

/// Obstacles grey, darker for taller; free white; outside the explorable area pale blue-grey.
void paint_world(Canvas& canvas, const World& world, double alpha = 1.0);
/// Known cells over the canvas: free white, occupied shaded by height (dark slate where no
/// height has been seen); unknown cells are left as they are (paint the truth faint first).
void paint_belief(Canvas& canvas, const BeliefMap& belief);
void paint_frontiers(Canvas& canvas, const FrontierMap& frontiers);
/// Picture scale: about 800 pixels across the longer side.
int default_pixels_per_cell(const GridGeometry& g);

}  // namespace coex
