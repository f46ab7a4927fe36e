#include "coexplore/map/world_generators.hpp"

#include <algorithm>
#include <cmath>

#include "coexplore/map/inflation.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {

constexpr double kResolution = 0.1;
// The free space stays connected at the planner's clearance (kGeneratedWorldClearance), not at
// the bare body's radius: a gap passable for the body but not for the planner cut off the rest
// of the world (random seed 9: the UGV never left its start).
constexpr double kStartRegion = 2.0;  // [m] square in the lower-left corner kept free

// Heights are whole centimetres so that map files store them exactly.
double random_height(Rng& rng, int min_cm = 30, int max_cm = 180) { return rng.uniform_int(min_cm, max_cm) * 0.01; }

// The size to generate: the paper's unless given.
WorldSize size_or_paper(const std::string& name, WorldSize size) { return size.width_m > 0 ? size : paper_size(name); }

// count scaled by the area against the paper's size, rounded (the paper's count at its size).
int scaled(int count, const std::string& name, WorldSize size) {
    const WorldSize p = paper_size(name);
    return static_cast<int>(std::lround(count * (size.width_m * size.height_m) / (p.width_m * p.height_m)));
}

World empty_world(const std::string& name, double width_m, double height_m) {
    World w(GridGeometry{static_cast<int>(std::lround(width_m / kResolution)),
                         static_cast<int>(std::lround(height_m / kResolution)), kResolution, 0.0, 0.0});
    w.set_name(name);
    w.set_airspace_free(true);
    w.set_start({1.0, 1.0});
    return w;
}

bool in_start_region(const GridGeometry& g, int x, int y) {
    const Vec2 p = g.center(Cell{x, y});
    return p.x < kStartRegion && p.y < kStartRegion;
}

// Fills the axis-aligned cell box [x0, x1) x [y0, y1) with an obstacle, clipped to the grid and
// sparing the start region.
void put_box(World& w, int x0, int y0, int x1, int y1, double height) {
    const GridGeometry& g = w.geometry();
    for (int y = std::max(0, y0); y < std::min(g.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(g.width, x1); ++x)
            if (!in_start_region(g, x, y)) w.set_obstacle(g.index(x, y), height);
}

}  // namespace

std::vector<int> unreachable_free_cells(const World& world, double ugv_radius_m);

namespace {

// Places a box unless it would push the cells no laser can see over the budget (3 % of the
// area; the contract is 4 %) or cut off free space from the start (more than a few cells that
// fill_unreachable_free_space would have to fill).
void put_box_checked(World& w, int x0, int y0, int x1, int y1, double height) {
    const GridGeometry& g = w.geometry();
    std::vector<std::pair<int, double>> before;  // (index, height or -1 when free)
    for (int y = std::max(0, y0); y < std::min(g.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(g.width, x1); ++x) {
            const int i = g.index(x, y);
            before.emplace_back(i, w.is_obstacle(i) ? w.height_m(i) : -1.0);
        }
    put_box(w, x0, y0, x1, y1, height);
    if (w.hidden_obstacle_count() <= 0.03 * g.size() && unreachable_free_cells(w, kGeneratedWorldClearance).size() <= 20) return;
    for (const auto& [i, h] : before) {
        if (h < 0) w.set_free(i);
        else w.set_obstacle(i, h);
    }
}

void put_disk(World& w, double cx, double cy, double radius, double height) {
    const GridGeometry& g = w.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const Vec2 p = g.center(Cell{x, y});
            if (std::hypot(p.x - cx, p.y - cy) <= radius && !in_start_region(g, x, y)) w.set_obstacle(g.index(x, y), height);
        }
}

}  // namespace

const std::vector<std::string>& environment_names() {
    static const std::vector<std::string> names{"maze", "fence", "random", "outdoor"};
    return names;
}

WorldSize paper_size(const std::string& name) { return name == "outdoor" ? WorldSize{17.0, 8.0} : WorldSize{20.0, 20.0}; }

World generate_world(const std::string& name, std::uint64_t seed, WorldSize size) {
    if (size.width_m != 0 || size.height_m != 0) {
        auto side_ok = [](double v) { return std::isfinite(v) && v >= kMinWorldSide && v <= kMaxWorldSide; };
        if (!side_ok(size.width_m) || !side_ok(size.height_m))
            throw InputError("--size", 0, "each side must be " + std::to_string(static_cast<int>(kMinWorldSide)) + " to " +
                                              std::to_string(static_cast<int>(kMaxWorldSide)) + " m");
    }
    if (name == "maze") return generate_maze(seed, size);
    if (name == "fence") return generate_fence(seed, size);
    if (name == "random") return generate_random(seed, size);
    if (name == "outdoor") return generate_outdoor(seed, size);
    throw InputError("--env", 0, "unknown environment '" + name + "' (expected maze, fence, random or outdoor)");
}

std::vector<int> unreachable_free_cells(const World& world, double ugv_radius_m) {
    const GridGeometry& g = world.geometry();
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(g.size()));
    for (int i = 0; i < g.size(); ++i) blocked[i] = !world.is_free(i);
    const std::vector<std::uint8_t> inflated = inflate(g, blocked, ugv_radius_m);
    std::vector<std::uint8_t> passable(inflated.size());
    for (std::size_t i = 0; i < passable.size(); ++i) passable[i] = !inflated[i];
    const int start = g.index(g.cell_at(world.start()));
    require(passable[start], "unreachable_free_cells: the start is not in free configuration space");
    const std::vector<std::uint8_t> reached = flood_fill(g, passable, start);
    // Cells within reach: within the body radius plus two cells of a reachable centre (the
    // extra margin keeps the corners of the map, which a round body cannot sweep, free).
    std::vector<std::uint8_t> swept(reached.size(), 0);
    const std::vector<Cell> disk = disk_offsets(ugv_radius_m + 2.0 * g.resolution_m, g.resolution_m);
    // The disk of a reached cell whose 4-neighbours are all reached adds nothing to those of the
    // reached cells on the boundary (a point within the radius of it is within the radius of the
    // last reached cell on the straight grid walk towards it), so only those are swept by disks.
    for (int i = 0; i < g.size(); ++i) {
        if (!reached[i]) continue;
        swept[i] = 1;
        const Cell c = g.cell_of_index(i);
        bool interior = true;
        for (int k = 0; k < 4 && interior; ++k) {
            const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
            interior = g.contains(nx, ny) && reached[g.index(nx, ny)];
        }
        if (interior) continue;
        for (const Cell& d : disk)
            if (g.contains(c.x + d.x, c.y + d.y)) swept[g.index(c.x + d.x, c.y + d.y)] = 1;
    }
    std::vector<int> out;
    for (int i = 0; i < g.size(); ++i)
        if (world.is_free(i) && !swept[i]) out.push_back(i);
    return out;
}

int fill_unreachable_free_space(World& world, double ugv_radius_m) {
    const GridGeometry& g = world.geometry();
    const std::vector<int> cells = unreachable_free_cells(world, ugv_radius_m);
    for (int i : cells) {
        double h = 0.3;
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (g.contains(nx, ny) && world.is_obstacle(g.index(nx, ny))) h = std::max(h, world.height_m(g.index(nx, ny)));
        }
        world.set_obstacle(i, h);
    }
    return static_cast<int>(cells.size());
}

World generate_maze(std::uint64_t seed, WorldSize size) {
    // Perfect maze (randomised depth-first search) on a lattice of 2.2 m cells (9 x 9 at the
    // paper's 20 m): corridors 2.0 m wide between walls 0.2 m thick; each wall segment gets its
    // own height.
    const WorldSize sz = size_or_paper("maze", size);
    World w = empty_world("maze", sz.width_m, sz.height_m);
    Rng rng(seed);
    constexpr int pitch = 22, wall = 2;
    const int n = std::max(1, static_cast<int>(std::floor(sz.width_m / (pitch * kResolution) + 1e-9)));
    const int rows = std::max(1, static_cast<int>(std::floor(sz.height_m / (pitch * kResolution) + 1e-9)));
    std::vector<std::uint8_t> visited(static_cast<std::size_t>(n * rows), 0);
    // walls_e[c]: wall east of lattice cell c; walls_n[c]: wall north of it.
    std::vector<std::uint8_t> wall_e(static_cast<std::size_t>(n * rows), 1), wall_n(static_cast<std::size_t>(n * rows), 1);
    std::vector<int> stack{0};
    visited[0] = 1;
    while (!stack.empty()) {
        const int c = stack.back();
        const int cx = c % n, cy = c / n;
        int options[4], count = 0;
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
            const int nx = cx + dx[k], ny = cy + dy[k];
            if (nx >= 0 && ny >= 0 && nx < n && ny < rows && !visited[ny * n + nx]) options[count++] = k;
        }
        if (count == 0) {
            stack.pop_back();
            continue;
        }
        const int k = options[rng.uniform_int(0, count - 1)];
        const int nc = (cy + dy[k]) * n + (cx + dx[k]);
        if (k == 0) wall_e[c] = 0;
        if (k == 1) wall_e[nc] = 0;
        if (k == 2) wall_n[c] = 0;
        if (k == 3) wall_n[nc] = 0;
        visited[nc] = 1;
        stack.push_back(nc);
    }
    for (int cy = 0; cy < rows; ++cy)
        for (int cx = 0; cx < n; ++cx) {
            const int c = cy * n + cx;
            const int x0 = cx * pitch, y0 = cy * pitch;
            if (cx < n - 1 && wall_e[c]) put_box(w, x0 + pitch - wall, y0, x0 + pitch, y0 + pitch, random_height(rng));
            if (cy < rows - 1 && wall_n[c]) put_box(w, x0, y0 + pitch - wall, x0 + pitch, y0 + pitch, random_height(rng));
            // Post at the lattice corner where walls meet, so that walls are continuous.
            const bool corner = cx < n - 1 && cy < rows - 1 &&
                                (wall_e[c] || wall_n[c] || wall_e[c + n] || wall_n[c + 1]);
            if (corner) put_box(w, x0 + pitch - wall, y0 + pitch - wall, x0 + pitch, y0 + pitch, random_height(rng));
        }
    fill_unreachable_free_space(w, kGeneratedWorldClearance);
    return w;
}

World generate_fence(std::uint64_t seed, WorldSize size) {
    // Fences: long thin walls (0.2 m thick, 5-12 m long) with gaps; clusters: groups of small
    // posts (0.3-0.5 m) around random centres. 6 fences and 8 clusters on the paper's 20 m x 20 m.
    const WorldSize sz = size_or_paper("fence", size);
    World w = empty_world("fence", sz.width_m, sz.height_m);
    const int wc = w.geometry().width, hc = w.geometry().height;
    Rng rng(seed);
    const int fences = scaled(6, "fence", sz);
    for (int f = 0; f < fences; ++f) {
        const bool horizontal = (f % 2) == 0;
        const int span = horizontal ? wc : hc, side = horizontal ? hc : wc;
        const int length = std::min(rng.uniform_int(50, 120), span);
        const int along = rng.uniform_int(0, span - length);
        const int across = rng.uniform_int(25, side - 25);
        const double h = random_height(rng, 50, 180);
        if (horizontal) put_box_checked(w, along, across, along + length, across + 2, h);
        else put_box_checked(w, across, along, across + 2, along + length, h);
    }
    const int clusters = scaled(8, "fence", sz);
    for (int k = 0; k < clusters; ++k) {
        const double cx = rng.uniform(3.0, sz.width_m - 2.0), cy = rng.uniform(3.0, sz.height_m - 2.0);
        const int posts = rng.uniform_int(5, 9);
        for (int p = 0; p < posts; ++p) {
            const int post = rng.uniform_int(3, 5);
            const int x0 = static_cast<int>((cx + rng.uniform(-1.8, 1.8)) / kResolution);
            const int y0 = static_cast<int>((cy + rng.uniform(-1.8, 1.8)) / kResolution);
            put_box_checked(w, x0, y0, x0 + post, y0 + post, random_height(rng, 30, 150));
        }
    }
    fill_unreachable_free_space(w, kGeneratedWorldClearance);
    return w;
}

World generate_random(std::uint64_t seed, WorldSize size) {
    // Obstacles of random size (0.3-1.0 m a side) placed uniformly over the area: 70 on the
    // paper's 20 m x 20 m.
    const WorldSize sz = size_or_paper("random", size);
    World w = empty_world("random", sz.width_m, sz.height_m);
    const int wc = w.geometry().width, hc = w.geometry().height;
    Rng rng(seed);
    const int count = scaled(70, "random", sz);
    for (int k = 0; k < count; ++k) {
        const int sx = rng.uniform_int(3, 10), sy = rng.uniform_int(3, 10);
        const int x0 = rng.uniform_int(0, wc - sx), y0 = rng.uniform_int(0, hc - sy);
        put_box_checked(w, x0, y0, x0 + sx, y0 + sy, random_height(rng));
    }
    fill_unreachable_free_space(w, kGeneratedWorldClearance);
    return w;
}

World generate_outdoor(std::uint64_t seed, WorldSize size) {
    // The 17 m x 8 m outdoor site: low walls, boxes, barrels (disks) and a cluster of crates
    // (3, 6, 5 and one cluster of 6 there; the counts scale with the area, margins stay).
    const WorldSize sz = size_or_paper("outdoor", size);
    World w = empty_world("outdoor", sz.width_m, sz.height_m);
    const int wc = w.geometry().width, hc = w.geometry().height;
    Rng rng(seed);
    const int walls = scaled(3, "outdoor", sz), boxes = scaled(6, "outdoor", sz), barrels = scaled(5, "outdoor", sz);
    for (int k = 0; k < walls; ++k) {  // low walls
        const int length = rng.uniform_int(20, 40);
        const int x0 = rng.uniform_int(30, std::max(30, wc - 10 - length)), y0 = rng.uniform_int(10, hc - 10);
        if (k % 2 == 0) put_box_checked(w, x0, y0, x0 + length, y0 + 2, random_height(rng, 30, 100));
        else put_box_checked(w, x0, y0 - length / 2, x0 + 2, y0 + length / 2, random_height(rng, 30, 100));
    }
    for (int k = 0; k < boxes; ++k) {  // boxes
        const int sx = rng.uniform_int(4, 9), sy = rng.uniform_int(4, 9);
        const int x0 = rng.uniform_int(25, wc - 5 - sx), y0 = rng.uniform_int(0, hc - sy);
        put_box_checked(w, x0, y0, x0 + sx, y0 + sy, random_height(rng));
    }
    for (int k = 0; k < barrels; ++k)  // barrels
        put_disk(w, rng.uniform(3.0, sz.width_m - 1.0), rng.uniform(0.5, sz.height_m - 0.5), rng.uniform(0.2, 0.4), random_height(rng, 60, 120));
    const double cx = rng.uniform(8.0, sz.width_m - 3.0), cy = rng.uniform(2.0, sz.height_m - 2.0);
    for (int k = 0; k < 6; ++k) {  // crates
        const int x0 = static_cast<int>((cx + rng.uniform(-1.2, 1.2)) / kResolution);
        const int y0 = static_cast<int>((cy + rng.uniform(-1.2, 1.2)) / kResolution);
        put_box_checked(w, x0, y0, x0 + 4, y0 + 4, random_height(rng, 30, 80));
    }
    fill_unreachable_free_space(w, kGeneratedWorldClearance);
    return w;
}

}  // namespace coex
