#pragma once
// Ground-truth 2.5D world: per cell obstacle or not, obstacle height, and whether the cell is
// part of the explorable area (cells unknown in a map file are outside it).
#include <string>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

class World {
public:
    World() = default;
    explicit World(GridGeometry geometry);

    const GridGeometry& geometry() const { return geometry_; }

    bool is_obstacle(int i) const { return obstacle_[checked(i)] != 0; }
    bool is_obstacle(Cell c) const { return is_obstacle(index_checked(c)); }
    double height_m(int i) const { return height_m_[checked(i)]; }
    bool explorable(int i) const { return explorable_[checked(i)] != 0; }
    bool explorable(Cell c) const { return explorable(index_checked(c)); }
    /// Free for a ground vehicle: inside the explorable area and not an obstacle.
    bool is_free(int i) const { return explorable(i) && !is_obstacle(i); }
    /// One flag per cell (index order), for loops that read millions of cells: is_obstacle and
    /// explorable without the bounds check.
    const std::vector<unsigned char>& obstacle_flags() const { return obstacle_; }
    const std::vector<unsigned char>& explorable_flags() const { return explorable_; }

    void set_obstacle(int i, double height_m);
    void set_free(int i);
    void set_outside(int i);

    /// Airspace at the UAV's flight altitude known to be free (generated worlds): planners may
    /// fly over unknown cells.
    bool airspace_free() const { return airspace_free_; }
    void set_airspace_free(bool v) { airspace_free_ = v; }
    const std::string& name() const { return name_; }
    void set_name(std::string n) { name_ = std::move(n); }
    /// Suggested start position of the vehicles [m].
    Vec2 start() const { return start_; }
    void set_start(Vec2 s) { start_ = s; }

    int explorable_count() const;
    int obstacle_count() const;
    /// Obstacle cells without any free 8-neighbour: no laser can ever observe them.
    int hidden_obstacle_count() const;

    bool operator==(const World& o) const {
        return geometry_ == o.geometry_ && obstacle_ == o.obstacle_ && height_m_ == o.height_m_ && explorable_ == o.explorable_ &&
               airspace_free_ == o.airspace_free_ && name_ == o.name_ && start_ == o.start_;
    }
    bool operator!=(const World& o) const { return !(*this == o); }

private:
    int checked(int i) const {
        require(i >= 0 && i < geometry_.size(), "World: cell index out of bounds");
        return i;
    }
    int index_checked(Cell c) const {
        require(geometry_.contains(c), "World: cell out of bounds");
        return geometry_.index(c);
    }

    GridGeometry geometry_;
    std::vector<unsigned char> obstacle_;
    std::vector<float> height_m_;
    std::vector<unsigned char> explorable_;
    bool airspace_free_ = false;
    std::string name_;
    Vec2 start_{};
};

}  // namespace coex
