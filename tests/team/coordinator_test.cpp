#include "coexplore/team/coordinator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace coex {

namespace {

// A strip of known free space inside walls (0.1 m cells): x in [x0, x1) m, y in [0.3, 2.7) m,
// walls 0.3 m thick; unknown beyond x0 and x1 (the open ends), so that frontier A lies along
// both ends. x0 = 0 means the left end is a wall as well.
BeliefMap strip(double x0_m, double x1_m, double length_m = 10.0) {
    const double res = 0.1;
    BeliefMap b(GridGeometry{static_cast<int>(std::lround(length_m / res)), 30, res, 0, 0});
    const GridGeometry& g = b.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const double cx = (x + 0.5) * res;
            const bool wall = y < 3 || y >= g.height - 3 || x < 3 || x >= g.width - 3 || (x0_m == 0 && cx < 0.3);
            const bool known = cx >= x0_m && cx < x1_m;
            if (wall && (known || y < 3 || y >= g.height - 3)) b.set(g.index(x, y), CellState::Occupied, 1.0f);
            else if (known) b.set(g.index(x, y), CellState::Free);
        }
    return b;
}

CoordinatorParams params() {
    CoordinatorParams p;
    p.airspace_free = true;
    return p;
}

VehicleState at_rest(VehicleKind kind, Vec2 p) {
    VehicleState s;
    s.kind = kind;
    s.p = p;
    return s;
}

// The vehicle t seconds along the trajectory it began at `start`.
VehicleState along(VehicleKind kind, const PiecewisePolynomial& trajectory, double start, double t) {
    VehicleState s;
    s.kind = kind;
    s.trajectory = &trajectory;
    s.trajectory_start_s = start;
    s.p = trajectory.evaluate(t - start);
    s.v = trajectory.evaluate(t - start, 1);
    s.a = trajectory.evaluate(t - start, 2);
    return s;
}

// A UGV and a UAV (team order) that followed their first plans d from time 0, one UGV replan
// period later: their next decisions.
std::vector<Decision> decide_one_period_on(Coordinator& team, const BeliefMap& b, const std::vector<Decision>& d) {
    const double t = CoordinatorParams{}.ugv.replan_period_s;
    const std::vector<VehicleState> v{along(VehicleKind::Ground, d[0].trajectory, 0.0, t),
                                      along(VehicleKind::Aerial, d[1].trajectory, 0.0, std::min(t, d[1].trajectory.duration() - 1e-6))};
    return team.decide(b, v, t);
}

// A room of 4 m x 4 m (0.1 m cells) closed on the right by a wall with a 0.3 m gap at y = 2 m,
// narrower than the UGV's 0.9 m planning disk; unknown beyond it.
BeliefMap room_with_gap() {
    BeliefMap b(GridGeometry{80, 40, 0.1, 0.0, 0.0});
    const GridGeometry& g = b.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x <= 40; ++x) {
            const bool wall = x == 0 || y == 0 || y == g.height - 1 || (x == 40 && (y < 19 || y > 21));
            b.set(g.index(x, y), wall ? CellState::Occupied : CellState::Free, wall ? 1.0f : -1.0f);
        }
    return b;
}

// One UGV on strip(1, 6) that observed it and made its first plan from (2, 1.5) at time 0.
struct LoneUgv {
    BeliefMap b = strip(1.0, 6.0);
    Coordinator team{b, {VehicleKind::Ground}, params()};
    std::vector<VehicleState> ugv{at_rest(VehicleKind::Ground, {2.0, 1.5})};
    Decision first;
    LoneUgv() {
        team.observe(b, {}, ugv, 0.0);
        first = team.decide(b, ugv, 0.0)[0];
    }
};

}  // namespace

TEST(Coordinator, UgvAtRestPlansAlongTheFieldAndFollows) {
    const BeliefMap b = strip(1.0, 6.0);
    Coordinator team(b, {VehicleKind::Ground}, params());
    const std::vector<VehicleState> ugv{at_rest(VehicleKind::Ground, {2.0, 1.5})};
    team.observe(b, {}, ugv, 0.0);
    const std::vector<Decision> d = team.decide(b, ugv, 0.0);
    ASSERT_EQ(d.size(), 1u);
    ASSERT_EQ(d[0].action, Action::Follow);
    ASSERT_TRUE(d[0].plan);
    EXPECT_EQ(d[0].plan->selector, Selector::Field);
    EXPECT_EQ(d[0].plan->outcome, Outcome::Followed);
    EXPECT_EQ(d[0].plan->failure, PlanFailure::None);
    // The nearer open end (x = 1 m), and the trajectory starts where the UGV stands.
    EXPECT_LT(d[0].plan->target.x, 1.3);
    EXPECT_EQ(team.frontiers().type(b.geometry().index(b.geometry().cell_at(d[0].plan->target))), FrontierType::A);
    const Vec2 p0 = d[0].trajectory.evaluate(0.0);
    EXPECT_NEAR(p0.x, 2.0, 1e-6);
    EXPECT_NEAR(p0.y, 1.5, 1e-6);
    EXPECT_NEAR(d[0].plan->duration_s, d[0].trajectory.duration(), 1e-12);
}

TEST(Coordinator, NoReplanBeforeThePeriodWhileTheTrajectoryIsSafe) {
    LoneUgv s;
    auto& [b, team, ugv, first] = s;
    ASSERT_EQ(first.action, Action::Follow);
    ugv = {along(VehicleKind::Ground, first.trajectory, 0.0, 1.0)};
    const Decision later = team.decide(b, ugv, 1.0)[0];
    EXPECT_EQ(later.action, Action::Keep);
    EXPECT_FALSE(later.plan);
}

TEST(Coordinator, PeriodicReplanKeepsTheTrajectoryUnlessTheNewOneIsClearlyShorter) {
    // The consistency rule: at the replanning period the UGV plans again from where it is; the
    // new trajectory to the same frontier is about as long as what remains, so it is kept.
    LoneUgv s;
    auto& [b, team, ugv, first] = s;
    ASSERT_EQ(first.action, Action::Follow);
    const double period = CoordinatorParams{}.ugv.replan_period_s;
    ASSERT_LT(period, first.trajectory.duration());
    ugv = {along(VehicleKind::Ground, first.trajectory, 0.0, period)};
    const Decision again = team.decide(b, ugv, period)[0];
    ASSERT_TRUE(again.plan);
    EXPECT_EQ(again.plan->outcome, Outcome::Kept);
    EXPECT_EQ(again.action, Action::Keep);
    EXPECT_GT(again.plan->duration_s, 0.8 * ugv[0].remaining_s(period));
}

TEST(Coordinator, UnsafeTrajectoryWithoutANewPlanStopsTheUgv) {
    LoneUgv s;
    auto& [b, team, ugv, first] = s;
    ASSERT_EQ(first.action, Action::Follow);
    // A wall seen right behind the UGV, across the strip, between it and its target; and
    // another ahead of it: nothing is reachable any more.
    const GridGeometry& g = b.geometry();
    std::vector<int> changed;
    for (int y = 0; y < g.height; ++y)
        for (const double x : {1.6, 3.0})
            if (b.set(g.index(g.cell_at({x, (y + 0.5) * 0.1})), CellState::Occupied, 1.0f)) changed.push_back(g.index(g.cell_at({x, (y + 0.5) * 0.1})));
    ugv = {along(VehicleKind::Ground, first.trajectory, 0.0, 0.1)};
    team.observe(b, changed, ugv, 0.1);
    const Decision d = team.decide(b, ugv, 0.1)[0];  // before kMinReplanInterval: only an unsafe trajectory replans this soon
    ASSERT_TRUE(d.plan);
    EXPECT_EQ(d.plan->outcome, Outcome::Failed);
    EXPECT_EQ(d.plan->failure, PlanFailure::NoReachableFrontier);
    EXPECT_EQ(d.action, Action::Stop);
}

TEST(Coordinator, UgvGivesUpAFrontierItStandsAtThatStaysAFrontier) {
    // The give-up rule: at rest within 0.3 m of its target, which is still a frontier (the laser
    // could not resolve it), the UGV leaves the frontier cells within 0.5 m of it to others.
    LoneUgv s;
    auto& [b, team, ugv, first] = s;
    ASSERT_EQ(first.action, Action::Follow);
    const Vec2 target = first.plan->target;
    const double end = first.trajectory.duration();
    ugv = {at_rest(VehicleKind::Ground, first.trajectory.evaluate(end))};
    ASSERT_LT(std::hypot(ugv[0].p.x - target.x, ugv[0].p.y - target.y), 0.3);
    team.observe(b, {}, ugv, end);
    const Decision next = team.decide(b, ugv, end)[0];
    const GridGeometry& g = b.geometry();
    int ignored = 0;
    for (int i : team.frontiers().cells()) {
        const Vec2 c = g.center(i);
        const bool near = std::hypot(c.x - target.x, c.y - target.y) <= 0.5;
        EXPECT_EQ(team.ugv_ignored()[i] != 0, near) << "cell " << c.x << ", " << c.y;
        ignored += near;
    }
    EXPECT_GT(ignored, 0);
    // Its next plan goes to a frontier cell it has not given up on.
    ASSERT_TRUE(next.plan);
    EXPECT_EQ(next.action, Action::Follow);
    EXPECT_GT(std::hypot(next.plan->target.x - target.x, next.plan->target.y - target.y), 0.5);
}

TEST(Coordinator, UgvWithoutAReachableFrontierDrivesToAViewAndDoesNotReturnToIt) {
    // A room closed by a wall with a 0.3 m gap (narrower than the 0.9 m planning disk): the
    // frontier beyond it is out of the field's domain. The UGV drives to a view of the gap;
    // standing there, what the view promised and the laser did not see is given up, so the
    // same view is not chosen again.
    const BeliefMap b = room_with_gap();
    Coordinator team(b, {VehicleKind::Ground}, params());
    std::vector<VehicleState> ugv{at_rest(VehicleKind::Ground, {1.0, 0.8})};
    team.observe(b, {}, ugv, 0.0);
    const Decision first = team.decide(b, ugv, 0.0)[0];
    ASSERT_TRUE(first.plan);
    EXPECT_EQ(first.plan->selector, Selector::View);
    ASSERT_EQ(first.action, Action::Follow) << to_string(first.plan->failure);
    const double end = first.trajectory.duration();
    ugv = {at_rest(VehicleKind::Ground, first.trajectory.evaluate(end))};
    team.observe(b, {}, ugv, end);  // nothing new seen there (the belief stays as it was)
    const Decision next = team.decide(b, ugv, end)[0];
    ASSERT_TRUE(next.plan);
    if (next.plan->selector == Selector::View && next.action == Action::Follow) {
        EXPECT_GT(std::hypot(next.plan->target.x - first.plan->target.x, next.plan->target.y - first.plan->target.y), 0.3);
    } else {
        EXPECT_EQ(next.plan->failure, PlanFailure::NoReachableFrontier);
    }
}

TEST(Coordinator, TheUavsTargetClaimsTheFrontierNearItFromTheUgv) {
    // The UGV stands nearer the left end; the UAV hovers at that end and flies to a target there.
    // Frontier-A cells within ugv.uav_claim_radius_m of the UAV's target are left to the UAV, so
    // the UGV's next plan heads for the right end; without the claim it keeps to the left.
    auto ugv_target_x = [](double claim_radius_m) {
        const BeliefMap b = strip(1.0, 7.0);
        CoordinatorParams p = params();
        p.ugv.uav_claim_radius_m = claim_radius_m;
        Coordinator team(b, {VehicleKind::Ground, VehicleKind::Aerial}, p);
        std::vector<VehicleState> v{at_rest(VehicleKind::Ground, {3.5, 1.5}), at_rest(VehicleKind::Aerial, {1.3, 1.5})};
        team.observe(b, {}, v, 0.0);
        const std::vector<Decision> d = team.decide(b, v, 0.0);
        EXPECT_EQ(d[0].action, Action::Follow);
        EXPECT_LT(d[0].plan->target.x, 1.3);  // the UAV was not moving yet: no claim
        EXPECT_EQ(d[1].action, Action::Follow);
        EXPECT_LT(d[1].plan->target.x, 2.0);  // the UAV's target lies at the left end
        const std::vector<Decision> again = decide_one_period_on(team, b, d);
        EXPECT_TRUE(again[0].plan);
        return again[0].plan ? again[0].plan->target.x : 0.0;
    };
    EXPECT_GT(ugv_target_x(2.0), 6.5);
    EXPECT_LT(ugv_target_x(0.0), 1.3);
}

TEST(Coordinator, TheUavsTargetClaimsTheUnknownCellsNearItFromTheUgvsViews) {
    // A room x in [4, 8) m closed by walls with a 0.3 m gap in each end (narrower than the
    // 0.9 m planning disk): no frontier is reachable, so the UGV plans to a view. It stands
    // nearer the right gap, and the UAV beside that gap flies to a target on the wall there.
    // Unknown cells within ugv.uav_claim_radius_m of that target are promised by no view, so
    // the UGV's next plan heads for a view of the left gap; without the claim it keeps to the
    // right one.
    auto ugv_view_x = [](double claim_radius_m) {
        BeliefMap b(GridGeometry{120, 40, 0.1, 0.0, 0.0});
        const GridGeometry& g = b.geometry();
        for (int y = 0; y < g.height; ++y)
            for (int x = 40; x <= 80; ++x) {
                const bool gap = y >= 19 && y <= 21;
                const bool wall = y == 0 || y == g.height - 1 || ((x == 40 || x == 80) && !gap);
                if (wall) b.set(g.index(x, y), CellState::Occupied, 1.0f);
                else if (x != 40 && x != 80) b.set(g.index(x, y), CellState::Free);
            }
        CoordinatorParams p = params();
        p.ugv.uav_claim_radius_m = claim_radius_m;
        // The UAV's rules that keep it away from where the UGV goes and what it will see are
        // off, so that its target lies where the UGV looks.
        p.uav.ugv_claim_radius_m = 0.0;
        p.team.laser_preview_m = 0.0;
        p.team.far_from_ugv_gain = 0.0;
        Coordinator team(b, {VehicleKind::Ground, VehicleKind::Aerial}, p);
        std::vector<VehicleState> v{at_rest(VehicleKind::Ground, {6.7, 1.0}), at_rest(VehicleKind::Aerial, {7.7, 2.0})};
        team.observe(b, {}, v, 0.0);
        const std::vector<Decision> d = team.decide(b, v, 0.0);
        EXPECT_TRUE(d[0].plan && d[0].plan->selector == Selector::View);
        EXPECT_EQ(d[0].action, Action::Follow);
        EXPECT_GT(d[0].plan->target.x, 6.0);  // the UAV was not moving yet: no claim
        EXPECT_EQ(d[1].action, Action::Follow);
        EXPECT_GT(d[1].plan->target.x, 7.5);  // the UAV's target lies at the right gap
        const std::vector<Decision> again = decide_one_period_on(team, b, d);
        EXPECT_TRUE(again[0].plan && again[0].plan->selector == Selector::View);
        return again[0].plan ? again[0].plan->target.x : 0.0;
    };
    EXPECT_LT(ugv_view_x(3.0), 6.0);
    EXPECT_GT(ugv_view_x(0.0), 6.0);
}

TEST(Coordinator, UavKeepsFlyingToTheSameGlobalTarget) {
    // Only the far end is unknown: no primitive gains, the global selector picks the far
    // frontier; a periodic replan picking it again keeps the trajectory flown.
    const BeliefMap b = strip(0.0, 8.0);
    Coordinator team(b, {VehicleKind::Aerial}, params());
    std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {1.0, 1.5})};
    team.observe(b, {}, uav, 0.0);
    const Decision first = team.decide(b, uav, 0.0)[0];
    ASSERT_EQ(first.action, Action::Follow);
    EXPECT_EQ(first.plan->selector, Selector::Global);
    const double t = CoordinatorParams{}.uav.replan_period_s;
    ASSERT_LT(t, first.trajectory.duration());
    uav = {along(VehicleKind::Aerial, first.trajectory, 0.0, t)};
    const Decision again = team.decide(b, uav, t)[0];
    ASSERT_TRUE(again.plan);
    EXPECT_EQ(again.plan->selector, Selector::Global);
    EXPECT_EQ(again.plan->outcome, Outcome::Kept);
    EXPECT_EQ(again.action, Action::Keep);
}

TEST(Coordinator, TheInsideOfABoxBesideTheUavIsNotGivenUp) {
    // Everything known but the inside of a box with 1 m walls the camera has seen. The UAV
    // hovers 0.65-1.05 m from the inside: within the flat footprint (1.15 m at 2 m, 60 deg), but
    // a surface at the walls' height is seen only within (2 - 1) tan(30 deg) = 0.58 m. Hovering
    // there for many frames is no evidence that the inside cannot be seen: the UAV still has a
    // target, the box.
    BeliefMap b = strip(0.0, 10.0);
    const GridGeometry& g = b.geometry();
    for (int y = 12; y <= 18; ++y)
        for (int x = 40; x <= 46; ++x) {
            const bool wall = x == 40 || x == 46 || y == 12 || y == 18;
            if (wall) b.set(g.index(x, y), CellState::Occupied, 1.0f);
            else b.set(g.index(x, y), CellState::Unknown);
        }
    ASSERT_EQ(b.state(Cell{41, 15}), CellState::Unknown);
    Coordinator team(b, {VehicleKind::Aerial}, params());
    const std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {3.5, 1.55})};
    for (int k = 0; k < 3 * Coordinator::kHopelessAfter; ++k) team.observe(b, {}, uav, 0.1 * k);
    const Decision d = team.decide(b, uav, 2.0)[0];
    ASSERT_TRUE(d.plan);
    EXPECT_EQ(d.plan->outcome, Outcome::Followed) << to_string(d.plan->failure);
    EXPECT_EQ(d.action, Action::Follow);
    EXPECT_GT(d.plan->target.x, 3.6);
}

TEST(Coordinator, ACellHiddenBehindAKnownWallIsNotGivenUpAtOnce) {
    // Everything known but a patch 0.2-0.3 m behind a 1 m wall 0.3 m from the UAV. The patch is
    // in the footprint and its expected surface (the ground: no obstacle beside it) in view, but
    // the wall, known, explains why it stays unseen: from its other side it would be seen.
    // Frames from here count 1 / kOccludedMissWeight, so after kHopelessAfter frames the UAV
    // still has a target there.
    BeliefMap b = strip(0.0, 10.0);
    const GridGeometry& g = b.geometry();
    for (int y = 3; y < 27; ++y) b.set(g.index(33, y), CellState::Occupied, 1.0f);
    for (int y = 10; y < 20; ++y)
        for (int x = 35; x <= 36; ++x) b.set(g.index(x, y), CellState::Unknown);
    Coordinator team(b, {VehicleKind::Aerial}, params());
    const std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {3.05, 1.5})};
    for (int k = 0; k < Coordinator::kHopelessAfter + 1; ++k) team.observe(b, {}, uav, 0.1 * k);
    const Decision d = team.decide(b, uav, 1.0)[0];
    ASSERT_TRUE(d.plan);
    EXPECT_EQ(d.plan->outcome, Outcome::Followed) << to_string(d.plan->failure);
}

namespace {
// strip(0, 10) with an unknown 0.3 m patch, cells x 42-44 and y 14-16 (4.2-4.5 m, 1.4-1.7 m).
BeliefMap strip_with_patch() {
    BeliefMap b = strip(0.0, 10.0);
    const GridGeometry& g = b.geometry();
    for (int y = 14; y <= 16; ++y)
        for (int x = 42; x <= 44; ++x) b.set(g.index(x, y), CellState::Unknown);
    return b;
}

// How many of the patch's 9 cells the team has given up.
int patch_hopeless(const Coordinator& team, const BeliefMap& b) {
    int n = 0;
    for (int y = 14; y <= 16; ++y)
        for (int x = 42; x <= 44; ++x) n += team.hopeless()[b.geometry().index(x, y)];
    return n;
}
}  // namespace

TEST(Coordinator, AnUnknownPatchThatMayBeAnUnseenTopIsNotGivenUpFromBesideIt) {
    // Everything known but a 0.3 m patch with nothing known beside it (its expected surface is
    // the ground), 0.7-1.0 m beside the UAV: in the flat footprint (1.15 m at 2 m, 60 deg), but
    // the top of a 1 m wall there (uav.unseen_obstacle_height_m) would be seen only within
    // (2 - 1) tan(30 deg) = 0.58 m. Misses from here count as occluded ones: after three times
    // kHopelessAfter frames the patch is not given up.
    const BeliefMap b = strip_with_patch();
    Coordinator team(b, {VehicleKind::Aerial}, params());
    const std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {3.5, 1.55})};
    for (int k = 0; k < 3 * Coordinator::kHopelessAfter; ++k) team.observe(b, {}, uav, 0.1 * k);
    EXPECT_EQ(patch_hopeless(team, b), 0);
    const Decision d = team.decide(b, uav, 2.0)[0];
    ASSERT_TRUE(d.plan);
    EXPECT_EQ(d.plan->outcome, Outcome::Followed) << to_string(d.plan->failure);
}

TEST(Coordinator, AMissWhereOnlyTheGroundWasInViewRaisesTheCellAndTheUavGoesNearer) {
    // The patch of the test above, 0.7-1.0 m beside the UAV: with uav.raise_missed_tops such a
    // miss makes each cell an expected 1 m top and does not count, however long the UAV stays;
    // the planner then predicts the patch seen only within 0.58 m and heads for it. Without,
    // each frame counts 1 / kOccludedMissWeight and the patch is given up after
    // kHopelessAfter x kOccludedMissWeight frames (the UAV passing a wall top it never came
    // near enough to see: maze-32-32-4 at 0.2 m ended "no target" at 0.977 that way).
    const BeliefMap b = strip_with_patch();
    const GridGeometry& g = b.geometry();
    const std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {3.5, 1.55})};
    const int frames = Coordinator::kHopelessAfter * Coordinator::kOccludedMissWeight;
    for (const bool raise : {true, false}) {
        CoordinatorParams p = params();
        p.uav.raise_missed_tops = raise;
        Coordinator team(b, {VehicleKind::Aerial}, p);
        for (int k = 0; k < (raise ? 2 * frames : frames); ++k) team.observe(b, {}, uav, 0.1 * k);
        int raised = 0;
        for (int y = 14; y <= 16; ++y)
            for (int x = 42; x <= 44; ++x) raised += team.raised()[g.index(x, y)];
        EXPECT_EQ(raised, raise ? 9 : 0);
        EXPECT_EQ(patch_hopeless(team, b), raise ? 0 : 9);
        if (!raise) continue;
        const Decision d = team.decide(b, uav, 10.0)[0];
        ASSERT_TRUE(d.plan);
        ASSERT_EQ(d.plan->outcome, Outcome::Followed) << to_string(d.plan->failure);
        EXPECT_GT(d.plan->target.x, 3.7);
        // Right above it, the misses count in full again: given up after kHopelessAfter frames.
        const std::vector<VehicleState> above{at_rest(VehicleKind::Aerial, {4.35, 1.55})};
        for (int k = 0; k < Coordinator::kHopelessAfter; ++k) team.observe(b, {}, above, 11.0 + 0.1 * k);
        EXPECT_EQ(patch_hopeless(team, b), 9);
    }
}

TEST(Coordinator, AnUnknownPatchRightBelowThatStaysUnseenIsGivenUp) {
    // The same patch straight below the UAV: a top up to 1 m would be in view, so each frame
    // counts in full; after kHopelessAfter frames it is given up and the UAV has no target.
    const BeliefMap b = strip_with_patch();
    Coordinator team(b, {VehicleKind::Aerial}, params());
    const std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {4.35, 1.55})};
    for (int k = 0; k < Coordinator::kHopelessAfter; ++k) team.observe(b, {}, uav, 0.1 * k);
    EXPECT_EQ(patch_hopeless(team, b), 9);
    const Decision d = team.decide(b, uav, 1.0)[0];
    ASSERT_TRUE(d.plan);
    EXPECT_EQ(d.plan->failure, PlanFailure::NoTarget);
}

TEST(Coordinator, WithHiddenFloorMissesOccludedACorridorFloorBetweenWallsIsNotGivenUpFromBesideIt) {
    // A 0.2 m corridor (cells x 50-51, y 10-20) between known 1 m walls (x 48-49 and 52-53),
    // its floor unknown: expected at the walls' top (1 m), which the camera would see from
    // 0.45 m beside it, unoccluded; but the walls hide the floor from there. Without
    // uav.hidden_floor_misses_occluded each frame is a full miss and the floor is given up after
    // kHopelessAfter frames (maze-32-32-2 at 0.1 m ended "no target" at 0.976 that way); with it
    // the misses count 1 / kOccludedMissWeight. Straight above the corridor nothing hides the
    // floor, and the misses count in full again.
    BeliefMap b = strip(0.0, 10.0);
    const GridGeometry& g = b.geometry();
    for (int y = 10; y <= 20; ++y) {
        for (int x : {48, 49, 52, 53}) b.set(g.index(x, y), CellState::Occupied, 1.0f);
        for (int x : {50, 51}) b.set(g.index(x, y), CellState::Unknown);
    }
    auto corridor_hopeless = [&](const Coordinator& team) {
        int n = 0;
        for (int y = 12; y <= 18; ++y)
            for (int x : {50, 51}) n += team.hopeless()[g.index(x, y)];
        return n;
    };
    const std::vector<VehicleState> beside{at_rest(VehicleKind::Aerial, {4.6, 1.55})};
    for (const bool rule : {true, false}) {
        CoordinatorParams p = params();
        p.uav.hidden_floor_misses_occluded = rule;
        Coordinator team(b, {VehicleKind::Aerial}, p);
        for (int k = 0; k < 2 * Coordinator::kHopelessAfter; ++k) team.observe(b, {}, beside, 0.1 * k);
        EXPECT_EQ(corridor_hopeless(team), rule ? 0 : 14) << rule;
        if (!rule) continue;
        const std::vector<VehicleState> above{at_rest(VehicleKind::Aerial, {5.05, 1.55})};
        for (int k = 0; k < Coordinator::kHopelessAfter; ++k) team.observe(b, {}, above, 2.0 + 0.1 * k);
        EXPECT_EQ(corridor_hopeless(team), 14);
    }
}

TEST(Coordinator, TheUavTurnsToTheUnknownPatchItHasNotMissed) {
    // Two equal unknown patches 3.2 m apart, the UAV halfway. The camera missed one of them
    // from beside it (as an unseen top could explain) for 6 frames: without uav.raise_missed_tops
    // that patch weighs 1 / (1 + kMissDiscount), and the UAV heads for the other; the other way
    // round likewise. With it, the missed patch is predicted seen only from nearer: the same.
    for (const bool raise : {false, true})
    for (const bool miss_left : {true, false}) {
        BeliefMap b = strip(0.0, 10.0);
        const GridGeometry& g = b.geometry();
        for (int y = 14; y <= 16; ++y)
            for (int x : {30, 31, 32, 62, 63, 64}) b.set(g.index(x, y), CellState::Unknown);
        CoordinatorParams p = params();
        p.uav.raise_missed_tops = raise;
        Coordinator team(b, {VehicleKind::Aerial}, p);
        const std::vector<VehicleState> beside{at_rest(VehicleKind::Aerial, {miss_left ? 2.35 : 7.15, 1.55})};
        for (int k = 0; k < Coordinator::kOccludedMissWeight; ++k) team.observe(b, {}, beside, 0.1 * k);
        for (int x : {30, 62}) EXPECT_EQ(team.hopeless()[g.index(x, 15)], 0);
        const std::vector<VehicleState> halfway{at_rest(VehicleKind::Aerial, {4.75, 1.55})};
        const Decision d = team.decide(b, halfway, 1.0)[0];
        ASSERT_TRUE(d.plan);
        ASSERT_EQ(d.plan->outcome, Outcome::Followed) << to_string(d.plan->failure);
        if (miss_left) EXPECT_GT(d.plan->target.x, 4.9);
        else EXPECT_LT(d.plan->target.x, 4.6);
    }
}

TEST(Coordinator, WithTheUavPartitionAUavLeavesTheCellsNearerAnotherOne) {
    // UAV A at x = 1.5 m, UAV B at 6.0 m: the partition's border is x = 3.75 m. A large unknown
    // patch at x = 4.0-4.5 m (B's part) and one unknown cell at x = 0.5 m (A's). Without the
    // partition A heads for the large patch; with it, for the single cell. With only the large
    // patch left, A is left without a target of its own and takes it after all.
    for (const bool partition : {false, true})
        for (const bool single_cell : {true, false}) {
            BeliefMap b = strip(0.0, 10.0);
            const GridGeometry& g = b.geometry();
            for (int y = 12; y <= 16; ++y)
                for (int x = 40; x <= 44; ++x) b.set(g.index(x, y), CellState::Unknown);
            if (single_cell) b.set(g.index(5, 15), CellState::Unknown);
            CoordinatorParams p = params();
            p.team.uav_partition = partition;
            Coordinator team(b, {VehicleKind::Aerial, VehicleKind::Aerial}, p);
            const std::vector<VehicleState> uavs{at_rest(VehicleKind::Aerial, {1.5, 1.5}), at_rest(VehicleKind::Aerial, {6.0, 1.5})};
            team.observe(b, {}, uavs, 0.0);
            const Decision a = team.decide(b, uavs, 0.0)[0];
            ASSERT_TRUE(a.plan);
            ASSERT_EQ(a.plan->outcome, Outcome::Followed) << to_string(a.plan->failure);
            if (partition && single_cell) EXPECT_LT(a.plan->target.x, 1.5) << "partition " << partition;
            else EXPECT_GT(a.plan->target.x, 2.5) << "partition " << partition << ", single cell " << single_cell;
        }
}

TEST(Coordinator, AFailedPlanIsRetriedOnlyAfterTheRetryDelay) {
    // Everything known: no target for the UAV.
    BeliefMap b = strip(0.0, 10.0);
    Coordinator team(b, {VehicleKind::Aerial}, params());
    const std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {5.0, 1.5})};
    team.observe(b, {}, uav, 0.0);
    const Decision first = team.decide(b, uav, 0.0)[0];
    ASSERT_TRUE(first.plan);
    EXPECT_EQ(first.plan->outcome, Outcome::Failed);
    EXPECT_EQ(first.plan->failure, PlanFailure::NoTarget);
    EXPECT_EQ(first.action, Action::Keep);
    EXPECT_FALSE(team.decide(b, uav, Coordinator::kRetryAfterFailure - 0.1)[0].plan);
    EXPECT_TRUE(team.decide(b, uav, Coordinator::kRetryAfterFailure)[0].plan);
}

TEST(Coordinator, ExhaustedOnlyAfterEveryVehicleRestedLongEnough) {
    const BeliefMap b = strip(0.0, 10.0);
    Coordinator team(b, {VehicleKind::Ground, VehicleKind::Aerial}, params());
    const std::vector<VehicleState> rest{at_rest(VehicleKind::Ground, {5.0, 1.5}), at_rest(VehicleKind::Aerial, {5.0, 1.5})};
    team.observe(b, {}, rest, 2.0);
    EXPECT_FALSE(team.exhausted(2.0 + Coordinator::kGiveUpAfter - 0.1));
    EXPECT_TRUE(team.exhausted(2.0 + Coordinator::kGiveUpAfter + 0.1));
    // One vehicle moving resets the clock.
    const PiecewisePolynomial hover({PolynomialPiece{5.0, Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, 1.5)}});
    std::vector<VehicleState> moving = rest;
    moving[1].trajectory = &hover;
    team.observe(b, {}, moving, 20.0);
    EXPECT_FALSE(team.exhausted(20.0 + Coordinator::kGiveUpAfter + 0.1));
}

TEST(Coordinator, TwoUgvsHeadForDifferentEnds) {
    // Two UGVs in the middle of a strip open at both ends, the first nearer the left end: it
    // plans first and goes left; the second, whose nearest end is also the left one, leaves the
    // frontier near the first's target to it (team.same_kind_claim_radius_m) and goes right.
    const BeliefMap b = strip(1.0, 9.0);
    Coordinator team(b, {VehicleKind::Ground, VehicleKind::Ground}, params());
    std::vector<VehicleState> v{at_rest(VehicleKind::Ground, {3.0, 1.5}), at_rest(VehicleKind::Ground, {4.5, 1.5})};
    team.observe(b, {}, v, 0.0);
    const std::vector<Decision> d = team.decide(b, v, 0.0);
    ASSERT_EQ(d[0].action, Action::Follow);
    ASSERT_EQ(d[1].action, Action::Follow);
    EXPECT_LT(d[0].plan->target.x, 1.3);
    EXPECT_GT(d[1].plan->target.x, 8.5);
    EXPECT_EQ(d[1].plan->vehicle_index, 1);
}

TEST(Coordinator, AUgvCutOffByAnotherDrivesBehindIt) {
    // A strip closed on the left and open on the right; the second UGV stands between the first
    // and the only frontier. Its planning disk, inflated by the first's planning radius, closes
    // the 2.4 m strip, so the first's field reaches nothing; it drives behind the second along
    // the path it would take without it, and stops short of the second's disk.
    const BeliefMap b = strip(0.0, 8.0);
    Coordinator team(b, {VehicleKind::Ground, VehicleKind::Ground}, params());
    const std::vector<VehicleState> v{at_rest(VehicleKind::Ground, {1.5, 1.5}), at_rest(VehicleKind::Ground, {4.0, 1.5})};
    team.observe(b, {}, v, 0.0);
    const std::vector<Decision> d = team.decide(b, v, 0.0);
    ASSERT_TRUE(d[0].plan && d[1].plan);
    EXPECT_EQ(d[1].plan->selector, Selector::Field);
    EXPECT_GT(d[1].plan->target.x, 7.5);
    EXPECT_EQ(d[0].plan->selector, Selector::Behind);
    ASSERT_EQ(d[0].action, Action::Follow) << to_string(d[0].plan->failure);
    const double sum_of_radii = 2 * CoordinatorParams{}.ugv.planning_radius_m();
    const Vec2 end = d[0].trajectory.evaluate(d[0].trajectory.duration());
    EXPECT_GT(end.x, 1.5 + Coordinator::kMinBehindPath);
    EXPECT_LT(end.x, 4.0 - sum_of_radii + 0.1);
    for (double t = 0; t <= d[0].trajectory.duration(); t += 0.05)
        EXPECT_GE(std::hypot(d[0].trajectory.evaluate(t).x - 4.0, d[0].trajectory.evaluate(t).y - 1.5), sum_of_radii - 0.1) << t;
}

// A room 10 m x 6 m (0.1 m cells) known for x in [1, x1) m, walls along y; open (unknown)
// beyond x = 1 and beyond x1, where x1 < 10 (else walled on the right).
BeliefMap wide_room(double x1_m) {
    BeliefMap b(GridGeometry{100, 60, 0.1, 0, 0});
    const GridGeometry& g = b.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const double cx = (x + 0.5) * 0.1;
            if (y < 3 || y >= g.height - 3 || x >= g.width - 3) b.set(g.index(x, y), CellState::Occupied, 1.0f);
            else if (cx >= 1.0 && cx < x1_m) b.set(g.index(x, y), CellState::Free);
        }
    return b;
}

TEST(Coordinator, TwoUgvsSplitTheFrontierByDrivingDistance) {
    // Without the claims: with team.ugv_partition the frontier cells nearer the second UGV by
    // driving (the right end) are its own, and it goes right although the left end is nearer to
    // it; without the partition both go left.
    const BeliefMap b = wide_room(9.0);
    const std::vector<VehicleState> v{at_rest(VehicleKind::Ground, {3.0, 1.5}), at_rest(VehicleKind::Ground, {4.5, 4.5})};
    for (const bool partition : {true, false}) {
        CoordinatorParams p = params();
        p.team.same_kind_claim_radius_m = 0;
        p.team.ugv_partition = partition;
        Coordinator team(b, {VehicleKind::Ground, VehicleKind::Ground}, p);
        team.observe(b, {}, v, 0.0);
        const std::vector<Decision> d = team.decide(b, v, 0.0);
        ASSERT_EQ(d[0].action, Action::Follow);
        ASSERT_EQ(d[1].action, Action::Follow);
        EXPECT_LT(d[0].plan->target.x, 1.3);
        if (partition) EXPECT_GT(d[1].plan->target.x, 8.5) << "partition";
        else EXPECT_LT(d[1].plan->target.x, 1.3) << "no partition";
    }
}

TEST(Coordinator, AUgvWhoseOwnFrontierIsOutOfReachTakesAnothers) {
    // Only the left end is open, and all of it is nearer the first UGV: the second has no
    // frontier of its own and plans to the first's rather than standing still.
    const BeliefMap b = wide_room(10.0);
    CoordinatorParams p = params();
    p.team.same_kind_claim_radius_m = 0;
    p.team.ugv_partition = true;
    Coordinator team(b, {VehicleKind::Ground, VehicleKind::Ground}, p);
    const std::vector<VehicleState> v{at_rest(VehicleKind::Ground, {3.0, 1.5}), at_rest(VehicleKind::Ground, {6.0, 4.5})};
    team.observe(b, {}, v, 0.0);
    const std::vector<Decision> d = team.decide(b, v, 0.0);
    ASSERT_EQ(d[1].action, Action::Follow);
    EXPECT_EQ(d[1].plan->selector, Selector::Field);
    EXPECT_LT(d[1].plan->target.x, 1.3);
}

TEST(Coordinator, AUgvPlansAroundAnotherOne) {
    // The second UGV stands near one wall of the strip between the first and the only open end:
    // its planning disk leaves a gap by the other wall, and the first's path passes it at the
    // sum of their planning radii at least.
    const BeliefMap b = strip(0.0, 8.0);
    Coordinator team(b, {VehicleKind::Ground, VehicleKind::Ground}, params());
    const Vec2 blocker{4.0, 0.8};
    std::vector<VehicleState> v{at_rest(VehicleKind::Ground, {1.5, 1.5}), at_rest(VehicleKind::Ground, blocker)};
    team.observe(b, {}, v, 0.0);
    const Decision d = team.decide(b, v, 0.0)[0];
    ASSERT_EQ(d.action, Action::Follow);
    const double apart = 2 * CoordinatorParams{}.ugv.planning_radius_m();
    double closest = 1e9;
    for (double s = 0; s <= d.trajectory.duration(); s += 0.02) {
        const Vec2 p = d.trajectory.evaluate(s);
        closest = std::min(closest, std::hypot(p.x - blocker.x, p.y - blocker.y));
    }
    EXPECT_GT(closest, apart - 0.1);  // one cell of the grid's rounding
    EXPECT_GT(d.plan->target.x, 7.5);
}

TEST(Coordinator, UavsLeaveEachOthersTargetsAlone) {
    // Two UAVs side by side over the far end: the second leaves the gain within
    // team.same_kind_claim_radius_m of the first's target to it (the first plans first).
    for (const bool saturate : {false, true}) {
        auto second_target = [saturate](double radius_m) {
            const BeliefMap b = strip(0.0, 5.0);
            CoordinatorParams p = params();
            p.team.same_kind_claim_radius_m = radius_m;
            p.uav.saturate_primitive_speed = saturate;
            Coordinator team(b, {VehicleKind::Aerial, VehicleKind::Aerial}, p);
            std::vector<VehicleState> v{at_rest(VehicleKind::Aerial, {4.0, 1.0}), at_rest(VehicleKind::Aerial, {4.0, 2.0})};
            team.observe(b, {}, v, 0.0);
            const std::vector<Decision> d = team.decide(b, v, 0.0);
            EXPECT_EQ(d[0].action, Action::Follow);
            // The second plans again once the first flies (the claim needs its target).
            v = {along(VehicleKind::Aerial, d[0].trajectory, 0.0, 0.0), v[1]};
            const Decision again = team.decide(b, v, Coordinator::kRetryAfterFailure + 1.0)[1];
            EXPECT_TRUE(again.plan);
            return std::make_pair(d[0].plan->target, again.plan ? again.plan->target : Vec2{});
        };
        const auto [first_with, second_with] = second_target(3.0);
        const auto [first_without, second_without] = second_target(0.0);
        const double apart_with = std::hypot(second_with.x - first_with.x, second_with.y - first_with.y);
        // Its camera must see past the claim: farther than the radius less the footprint's half
        // diagonal (1.15 m across each half at 2 m and 60 degrees); the trimmed tree's target,
        // for which this map was made, ends within half a metre of the radius.
        const double half_diagonal = std::hypot(1.155, 1.155);
        EXPECT_GT(apart_with, saturate ? 3.0 - half_diagonal : 3.0 - 0.5) << saturate;
        EXPECT_LT(std::hypot(second_without.x - first_without.x, second_without.y - first_without.y), apart_with) << saturate;
    }
}

TEST(Coordinator, AUgvsKeptViewGainsFollowTheOtherUgvsDisks) {
    // A room closed by a wall with a 0.3 m gap (as above): both UGVs plan views of it. The
    // second stands in a new place at every frame, its disk shading the gap from some views of
    // the first. The first's view gains kept between frames (ViewGainCache), told of the disks'
    // cells then and now, give the decisions of gains computed anew at every frame.
    const BeliefMap b = room_with_gap();
    const std::vector<VehicleKind> kinds{VehicleKind::Ground, VehicleKind::Ground};
    CoordinatorParams anew_params = params();
    anew_params.keep_view_gains = false;
    Coordinator kept_team(b, kinds, params()), anew_team(b, kinds, anew_params);
    const Vec2 first{1.0, 0.8};
    const std::vector<Vec2> second{{1.0, 3.2}, {3.3, 2.0}, {2.4, 2.6}, {3.3, 1.2}, {1.0, 3.2}, {2.6, 1.6}};
    std::vector<Vec2> first_targets;
    for (std::size_t k = 0; k < second.size(); ++k) {
        const double t = 10.0 * static_cast<double>(k);  // beyond any retry delay
        const std::vector<VehicleState> v{at_rest(VehicleKind::Ground, first), at_rest(VehicleKind::Ground, second[k])};
        kept_team.observe(b, {}, v, t);
        anew_team.observe(b, {}, v, t);
        const std::vector<Decision> kept = kept_team.decide(b, v, t), anew = anew_team.decide(b, v, t);
        for (std::size_t j = 0; j < kinds.size(); ++j) {
            ASSERT_EQ(kept[j].plan.has_value(), anew[j].plan.has_value()) << k << ' ' << j;
            if (!kept[j].plan) continue;
            EXPECT_EQ(kept[j].plan->selector, anew[j].plan->selector) << k << ' ' << j;
            EXPECT_EQ(kept[j].plan->failure, anew[j].plan->failure) << k << ' ' << j;
            EXPECT_EQ(kept[j].plan->target.x, anew[j].plan->target.x) << k << ' ' << j;
            EXPECT_EQ(kept[j].plan->target.y, anew[j].plan->target.y) << k << ' ' << j;
        }
        ASSERT_TRUE(kept[0].plan);
        EXPECT_EQ(kept[0].plan->selector, Selector::View) << k;
        first_targets.push_back(kept[0].plan->target);
    }
    // The second's disk did move the first's view.
    EXPECT_TRUE(std::any_of(first_targets.begin(), first_targets.end(),
                            [&](Vec2 p) { return p.x != first_targets[0].x || p.y != first_targets[0].y; }));
}

}  // namespace coex

namespace coex {

TEST(Coordinator, AUavPastWhatItHasSeenReplansAtItsCommitAndBrakesOverSeenCellsWhenThatFails) {
    // Airspace not declared free; seen free cells for x < 2.5 m, unknown beyond. The UAV's
    // trajectory may go on over the unknown cells (uav.commit_s); at the commit the unknown cells
    // turn out to be outside the map: nothing is left, and the UAV brakes where it has seen.
    BeliefMap b(GridGeometry{100, 40, 0.1, 0, 0});
    const GridGeometry& g = b.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < 25; ++x) b.set(g.index(x, y), CellState::Free);
    CoordinatorParams p;
    p.airspace_free = false;
    ASSERT_GT(p.uav.commit_s, 0.0);
    Coordinator team(b, {VehicleKind::Aerial}, p);
    std::vector<VehicleState> uav{at_rest(VehicleKind::Aerial, {1.2, 2.0})};
    team.observe(b, {}, uav, 0.0);
    const Decision first = team.decide(b, uav, 0.0)[0];
    ASSERT_EQ(first.action, Action::Follow);
    bool over_unknown = false;
    for (double t = 0; t <= first.trajectory.duration(); t += 0.05) {
        const Vec2 q = first.trajectory.evaluate(t);
        over_unknown = over_unknown || b.state(g.index(g.cell_at(q))) == CellState::Unknown;
        if (t <= p.uav.commit_s + UavConfig::kCommitLate_s) {
            EXPECT_LT(q.x, 2.5) << t;
        }
    }
    ASSERT_TRUE(over_unknown);
    // Before the commit no replan; at it, one.
    const double commit = p.uav.commit_s;
    uav = {along(VehicleKind::Aerial, first.trajectory, 0.0, commit - 0.1)};
    EXPECT_FALSE(team.decide(b, uav, commit - 0.1)[0].plan);
    std::vector<int> changed;
    for (int y = 0; y < g.height; ++y)
        for (int x = 25; x < g.width; ++x) {
            b.set(g.index(x, y), CellState::Outside);
            changed.push_back(g.index(x, y));
        }
    uav = {along(VehicleKind::Aerial, first.trajectory, 0.0, commit)};
    team.observe(b, changed, uav, commit);
    const Decision second = team.decide(b, uav, commit)[0];
    ASSERT_TRUE(second.plan);
    EXPECT_EQ(second.plan->outcome, Outcome::Failed);
    ASSERT_EQ(second.action, Action::Follow);
    const PiecewisePolynomial& stop = second.trajectory;
    ASSERT_EQ(stop.pieces(), 1);
    EXPECT_NEAR(stop.evaluate(0).x, uav[0].p.x, 1e-12);
    EXPECT_NEAR(stop.evaluate(0, 1).x, uav[0].v.x, 1e-12);
    const Vec2 rest = stop.evaluate(stop.duration(), 1);
    EXPECT_NEAR(std::hypot(rest.x, rest.y), 0.0, 1e-12);
    for (double t = 0; t <= stop.duration(); t += 0.02) {
        EXPECT_EQ(b.state(g.index(g.cell_at(stop.evaluate(t)))), CellState::Free) << t;
    }
}

}  // namespace coex
