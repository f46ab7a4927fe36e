#include "coexplore/map/belief_map.hpp"

#include <gtest/gtest.h>

#include "coexplore/map/world.hpp"

namespace coex {

TEST(World, BoundsAreChecked) {
    World w(GridGeometry{10, 5, 0.1, 0, 0});
    EXPECT_THROW((void)w.is_obstacle(50), PreconditionError);
    EXPECT_THROW((void)w.is_obstacle(Cell{10, 0}), PreconditionError);
    EXPECT_THROW((void)w.is_obstacle(-1), PreconditionError);
    EXPECT_THROW(World(GridGeometry{0, 5, 0.1, 0, 0}), PreconditionError);
    EXPECT_THROW(w.set_obstacle(3, -1.0), PreconditionError);
}

TEST(GridGeometry, MetricConversionsRoundTrip) {
    const GridGeometry g{20, 10, 0.5, -3.0, 2.0};
    const Cell c{7, 4};
    EXPECT_EQ(g.cell_at(g.center(c)), c);
    EXPECT_DOUBLE_EQ(g.center(c).x, -3.0 + 7.5 * 0.5);
    EXPECT_FALSE(g.contains_point({-3.1, 2.5}));
}

TEST(BeliefMap, IntegrateReturnsEachChangedCellOnce) {
    BeliefMap m(GridGeometry{10, 10, 0.1, 0, 0});
    Observation obs{{3, CellState::Free, -1}, {4, CellState::Occupied, 1.2f}, {3, CellState::Free, -1}};
    const auto changed = m.integrate(obs, Observer::Ugv);
    EXPECT_EQ(changed, (std::vector<int>{3, 4}));
    EXPECT_EQ(m.state(4), CellState::Occupied);
    EXPECT_FLOAT_EQ(m.height_m(4), 1.2f);
    EXPECT_EQ(m.first_observer(3), Observer::Ugv);
    // Seeing the same again changes nothing; a UAV adding a height changes the cell.
    EXPECT_TRUE(m.integrate(obs, Observer::Uav).empty());
    const auto again = m.integrate({{5, CellState::Occupied, -1}, {5, CellState::Occupied, 0.7f}}, Observer::Uav);
    EXPECT_EQ(again, std::vector<int>{5});
    EXPECT_EQ(m.first_observer(5), Observer::Uav);
    EXPECT_EQ(m.first_observer(3), Observer::Ugv);
}

TEST(BeliefMap, OutsideCellsStayOutside) {
    World w(GridGeometry{4, 4, 0.1, 0, 0});
    w.set_outside(5);
    BeliefMap m = BeliefMap::for_world(w);
    EXPECT_EQ(m.state(5), CellState::Outside);
    EXPECT_TRUE(m.integrate({{5, CellState::Free, -1}}, Observer::Ugv).empty());
    EXPECT_EQ(m.state(5), CellState::Outside);
}

}  // namespace coex
