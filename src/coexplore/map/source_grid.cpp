#include "coexplore/map/source_grid.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "coexplore/map/inflation.hpp"
#include "coexplore/map/movingai_map.hpp"
#include "coexplore/map/ros_map.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

int SourceGrid::count(SourceCell c) const {
    return static_cast<int>(std::count(cells.begin(), cells.end(), c));
}

namespace {

SourceGrid load_by_extension(const std::string& path, const MapOptions& options) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".yaml" || ext == ".yml") return load_ros_map(path);
    if (ext == ".map") return load_movingai_map(path, options.map_resolution_m);
    throw InputError(path, 0, "unknown map format (expected .yaml for ROS map_server or .map for MovingAI)");
}

// Cells along one side of the grid at another resolution (resample's rule), as a double so that
// a tiny resolution cannot overflow the int.
double cells_at(double side_m, double resolution_m) { return std::ceil(side_m / resolution_m - 1e-9); }

}  // namespace

SourceGrid load_source_grid(const std::string& path, const MapOptions& options) {
    const double r = options.planning_resolution_m;
    if (!(r > 0.0) || !std::isfinite(r)) throw InputError("--resolution", 0, "must be a positive number of metres per cell");
    SourceGrid grid = load_by_extension(path, options);
    const GridGeometry& g = grid.geometry;
    require_grid_size(cells_at(g.width_m(), r), cells_at(g.height_m(), r), path, 0,
                      "the map at the planning resolution (--resolution)");
    return grid;
}

SourceGrid resample(const SourceGrid& source, double resolution_m) {
    require(resolution_m > 0.0, "resample: resolution must be positive");
    const GridGeometry& sg = source.geometry;
    if (std::abs(sg.resolution_m - resolution_m) < 1e-12) return source;
    SourceGrid out;
    out.name = source.name;
    out.airspace_free = source.airspace_free;
    out.start = source.start;
    const double width = cells_at(sg.width_m(), resolution_m), height = cells_at(sg.height_m(), resolution_m);
    require(grid_size_ok(width, height),
            "resample: the grid at the new resolution is empty or larger than kMaxGridCells (load_source_grid checks it)");
    out.geometry = GridGeometry{static_cast<int>(width), static_cast<int>(height), resolution_m, sg.origin_x_m, sg.origin_y_m};
    const GridGeometry& tg = out.geometry;
    const bool heights = !source.height_m.empty();
    out.cells.assign(static_cast<std::size_t>(tg.size()), SourceCell::Unknown);
    if (heights) out.height_m.assign(out.cells.size(), 0.0f);

    if (sg.resolution_m > resolution_m) {
        // Coarser source: sample it at each target cell centre.
        for (int i = 0; i < tg.size(); ++i) {
            const Cell c = sg.cell_at(tg.center(i));
            if (!sg.contains(c)) continue;
            out.cells[i] = source.cells[sg.index(c)];
            if (heights) out.height_m[i] = source.height_m[sg.index(c)];
        }
        return out;
    }
    // Finer source: aggregate the source cells whose centres lie in each target cell.
    std::vector<int> n_free(out.cells.size(), 0), n_unknown(out.cells.size(), 0), n_occ(out.cells.size(), 0);
    for (int j = 0; j < sg.size(); ++j) {
        const Cell c = tg.cell_at(sg.center(j));
        if (!tg.contains(c)) continue;
        const int i = tg.index(c);
        switch (source.cells[j]) {
            case SourceCell::Free: ++n_free[i]; break;
            case SourceCell::Unknown: ++n_unknown[i]; break;
            case SourceCell::Occupied:
                ++n_occ[i];
                if (heights) out.height_m[i] = std::max(out.height_m[i], source.height_m[j]);
                break;
        }
    }
    for (int i = 0; i < tg.size(); ++i) {
        if (n_occ[i] > 0) out.cells[i] = SourceCell::Occupied;
        else if (n_free[i] > 0 && n_free[i] >= n_unknown[i]) out.cells[i] = SourceCell::Free;
        else out.cells[i] = SourceCell::Unknown;
    }
    return out;
}

UnknownCells unknown_rule(const SourceGrid& source, const MapOptions& options) {
    if (options.unknown) return *options.unknown;
    return source.unknown ? *source.unknown : UnknownCells::Auto;
}

World world_from_source(const SourceGrid& source, const MapOptions& options) {
    if (!(options.obstacle_height_m >= 0.0) || !std::isfinite(options.obstacle_height_m))
        throw InputError("--obstacle-height", 0, "must be a non-negative number");
    SourceGrid settled = source;
    settle_unknown_cells(settled, unknown_rule(source, options), options.obstacle_height_m);
    const SourceGrid grid = resample(settled, options.planning_resolution_m);
    World world(grid.geometry);
    world.set_name(grid.name);
    world.set_airspace_free(grid.airspace_free);
    const bool heights = !grid.height_m.empty();
    for (int i = 0; i < grid.geometry.size(); ++i) {
        switch (grid.cells[i]) {
            case SourceCell::Free: world.set_free(i); break;
            case SourceCell::Occupied:
                world.set_obstacle(i, heights ? grid.height_m[i] : options.obstacle_height_m);
                break;
            case SourceCell::Unknown: world.set_outside(i); break;
        }
    }
    wall_in_outside(world, options.obstacle_height_m);
    world.set_start(grid.start ? *grid.start : default_start(world));
    return world;
}

Vec2 default_start(const World& world) {
    // The first free cell (lowest y, then x) with kStartClearance of free space around it; the
    // first free cell when no cell has that much room.
    constexpr double kStartClearance = 0.5;  // [m] UGV radius 0.3 m + safety margin 0.15 m, rounded up
    const GridGeometry& g = world.geometry();
    const std::vector<Cell> disk = disk_offsets(kStartClearance, g.resolution_m);
    int first_free = -1;
    for (int i = 0; i < g.size(); ++i) {
        if (!world.is_free(i)) continue;
        if (first_free < 0) first_free = i;
        const Cell c = g.cell_of_index(i);
        bool clear = true;
        for (const Cell& d : disk) {
            const int nx = c.x + d.x, ny = c.y + d.y;
            if (!g.contains(nx, ny) || !world.is_free(g.index(nx, ny))) {
                clear = false;
                break;
            }
        }
        if (clear) return g.center(i);
    }
    return first_free >= 0 ? g.center(first_free) : world.start();
}

BeliefMap belief_from_source(const SourceGrid& source, const MapOptions& options) {
    const SourceGrid grid = resample(source, options.planning_resolution_m);
    BeliefMap belief(grid.geometry);
    const bool heights = !grid.height_m.empty();
    for (int i = 0; i < grid.geometry.size(); ++i) {
        if (grid.cells[i] == SourceCell::Free) belief.set(i, CellState::Free);
        else if (grid.cells[i] == SourceCell::Occupied)
            belief.set(i, CellState::Occupied, heights ? grid.height_m[i] : static_cast<float>(options.obstacle_height_m));
    }
    return belief;
}

}  // namespace coex
