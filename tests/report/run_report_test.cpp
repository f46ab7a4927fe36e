#include "coexplore/report/run_report.hpp"

#include <gtest/gtest.h>

namespace coex {

TEST(RunReport, AnExhaustedRunNamesEachVehicleAndWhatBlockedIt) {
    RunResult r;
    r.vehicles.resize(2);
    r.vehicles[0].name = "ugv";
    r.vehicles[1].name = "uav";
    r.vehicles[1].kind = VehicleKind::Aerial;
    PlanEvent a;
    a.vehicle_index = 0;
    a.failure = PlanFailure::DescentStalled;
    a.t_s = 3.0;
    PlanEvent b = a;
    b.failure = PlanFailure::NoReachableFrontier;
    b.t_s = 7.5;
    b.position = {1.5, 2.0};
    r.plans = {a, b};
    r.end_reason = EndReason::Exhausted;
    const nlohmann::json j = run_summary_json(r, TeamMode::Collab, PlannerKind::Paper, 1);
    ASSERT_TRUE(j.contains("blocked"));
    EXPECT_EQ(j["blocked"]["ugv"]["failure"], to_string(PlanFailure::NoReachableFrontier));  // its last call
    EXPECT_EQ(j["blocked"]["ugv"]["t_s"], 7.5);
    EXPECT_EQ(j["blocked"]["ugv"]["position"][0], 1.5);
    EXPECT_EQ(j["blocked"]["uav"]["failure"], "never planned");
    r.end_reason = EndReason::TimeLimit;
    EXPECT_FALSE(run_summary_json(r, TeamMode::Collab, PlannerKind::Paper, 1).contains("blocked"));
}

}  // namespace coex
