#pragma once
// A map as a file gives it, at the file's own resolution: free / occupied / unknown per cell,
// optionally obstacle heights. Converted to a World or a BeliefMap at the planning resolution.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/grid.hpp"
#include "coexplore/map/unknown_cells.hpp"
#include "coexplore/map/world.hpp"

namespace coex {

enum class SourceCell : std::int8_t { Unknown = -1, Free = 0, Occupied = 1 };

struct SourceGrid {
    GridGeometry geometry;            ///< at the source's resolution
    std::vector<SourceCell> cells;    ///< row-major, iy = 0 is the smallest y
    std::vector<float> height_m;      ///< empty when the source has no heights
    bool airspace_free = false;       ///< from the height extension's metadata
    std::optional<Vec2> start;        ///< the ROS YAML's `start: [x, y]` [m], when it has one
    std::optional<UnknownCells> unknown;  ///< the ROS YAML's `unknown:`, when it has one
    std::string name;

    int count(SourceCell c) const;
};

/// Options shared by every command that reads a map file.
struct MapOptions {
    double map_resolution_m = 0.0;      ///< metric size of one MovingAI character (required for .map)
    double obstacle_height_m = 1.0;     ///< height of obstacles from 2D sources [m]
    double planning_resolution_m = 0.1; ///< resolution of the planning grid [m/cell]
    /// What unknown cells of the file are in the ground truth (--unknown); unset: the map
    /// YAML's `unknown:`, else UnknownCells::Auto.
    std::optional<UnknownCells> unknown;
};

/// The rule world_from_source applies: options.unknown, else the file's, else Auto.
UnknownCells unknown_rule(const SourceGrid& source, const MapOptions& options);

/// Reads a ROS map_server YAML (+PGM/PNG) or a MovingAI .map file, by extension.
SourceGrid load_source_grid(const std::string& path, const MapOptions& options);

/// Ground truth at the planning resolution. Unknown source cells are settled by unknown_rule
/// (see unknown_cells.hpp): free, occupied, or outside the explorable area behind a wall of
/// obstacle cells; obstacles without a height get options.obstacle_height_m.
World world_from_source(const SourceGrid& source, const MapOptions& options);

/// Start for worlds from map files: the first free cell with 0.5 m of free space around it
/// (room for the UGV and its safety margin), else the first free cell.
Vec2 default_start(const World& world);

/// Belief map at the planning resolution: free, occupied and unknown as the source says.
BeliefMap belief_from_source(const SourceGrid& source, const MapOptions& options);

/// Resamples to another resolution: a target cell is occupied if any source cell whose centre
/// lies in it is occupied (heights: the maximum), else free if free source cells are at least as
/// many as unknown ones, else unknown. Coarser sources are sampled at the target cell centre.
SourceGrid resample(const SourceGrid& source, double resolution_m);

}  // namespace coex
