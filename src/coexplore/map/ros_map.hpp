#pragma once
// ROS map_server format: YAML (image, resolution, origin, negate, occupied_thresh, free_thresh,
// optional mode) + PGM or PNG. Our extension for 2.5D: `height_image:` (grey levels) with
// `height_scale:` (metres per grey level) and `airspace_free:`.
#include <string>

#include "coexplore/map/source_grid.hpp"
#include "coexplore/map/world.hpp"

namespace coex {

/// Applies the map_server thresholds to one grey value: p = (255 - v) / 255 (v / 255 when
/// negated); occupied if p > occupied_thresh, free if p < free_thresh, else unknown.
SourceCell classify_grey(int grey, bool negate, double occupied_thresh, double free_thresh);

SourceGrid load_ros_map(const std::string& yaml_path);

/// Writes PREFIX.yaml, PREFIX.pgm and PREFIX.height.pgm (heights in centimetres per grey level).
/// Free is 254, occupied 0, outside 205 (unknown), as map_saver writes them.
void save_ros_map(const World& world, const std::string& prefix);

/// Writes a belief map in the same format (unknown cells grey 205).
void save_ros_belief(const BeliefMap& belief, const std::string& prefix);

}  // namespace coex
