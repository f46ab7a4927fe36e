#pragma once
// UGV laser: 360 degrees in the horizontal plane. Each ray walks the grid cell by cell
// (Amanatides & Woo 1987) up to the range; cells along it are observed free, the first obstacle
// cell is observed occupied and stops the ray. Obstacle interiors are never seen.
#include <cstdint>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/world.hpp"

namespace coex {

struct LaserParams {
    double range_m = 6.0;
    double angular_resolution_deg = 0.5;
};

class LaserScanner {
public:
    explicit LaserScanner(LaserParams params = {});
    const LaserParams& params() const { return params_; }
    /// One scan from position p [m]; each cell appears once in the result.
    Observation scan(const World& world, Vec2 p);

private:
    LaserParams params_;
    std::vector<std::uint32_t> stamp_;
    std::uint32_t generation_ = 0;
};

}  // namespace coex
