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

TEST(BeliefMap, TheKnownBoxHoldsEveryCellThatWasFreeOrOccupied) {
    World w(GridGeometry{20, 10, 0.1, 0, 0});
    for (int x = 0; x < 20; ++x) w.set_outside(w.geometry().index(x, 0));
    BeliefMap m = BeliefMap::for_world(w);
    const GridGeometry& g = m.geometry();
    EXPECT_TRUE(m.known_box().empty());  // Outside cells are not known
    m.integrate({{g.index(5, 3), CellState::Free, -1}}, Observer::Ugv);
    EXPECT_EQ(m.known_box(), (GridBox{5, 3, 6, 4}));
    m.integrate({{g.index(2, 7), CellState::Occupied, 1.0f}, {g.index(9, 4), CellState::Free, -1}}, Observer::Ugv);
    EXPECT_EQ(m.known_box(), (GridBox{2, 3, 10, 8}));
    m.integrate({{g.index(15, 0), CellState::Free, -1}}, Observer::Ugv);  // Outside: not integrated
    EXPECT_EQ(m.known_box(), (GridBox{2, 3, 10, 8}));
    m.set(g.index(12, 9), CellState::Occupied);
    EXPECT_EQ(m.known_box(), (GridBox{2, 3, 13, 10}));
    m.set(g.index(12, 9), CellState::Unknown);  // it only grows
    EXPECT_EQ(m.known_box(), (GridBox{2, 3, 13, 10}));
}

TEST(GridBox, UnitesAndContains) {
    const GridGeometry g{10, 8, 0.1, 0, 0};
    const GridBox a{2, 2, 4, 5};
    EXPECT_TRUE(GridBox{}.empty());
    EXPECT_EQ(GridBox{}.with(3, 1), (GridBox{3, 1, 4, 2}));
    EXPECT_EQ(a.with(7, 0), (GridBox{2, 0, 8, 5}));
    EXPECT_EQ(a.united(GridBox{}), a);
    EXPECT_EQ(GridBox{}.united(a), a);
    EXPECT_EQ(a.united(GridBox{6, 1, 7, 3}), (GridBox{2, 1, 7, 5}));
    EXPECT_TRUE(GridBox::all(g).contains(a));
    EXPECT_FALSE(a.contains(GridBox::all(g)));
    EXPECT_TRUE(a.contains(GridBox{}));
    EXPECT_TRUE(a.contains(3, 4));
    EXPECT_FALSE(a.contains(4, 4));
}

}  // namespace coex
