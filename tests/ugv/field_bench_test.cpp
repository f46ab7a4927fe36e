// run_field_bench (the paper's Table 2): a UGV exploring alone with the planner's field, the
// same update solved by both SOR orders and by multigrid.
#include "coexplore/ugv/field_bench.hpp"

#include <gtest/gtest.h>

#include "coexplore/map/world_generators.hpp"

namespace coex {

TEST(FieldBench, ExploresAWorldWithEitherSolverOfThePlannerAndTheFieldsAgree) {
    // The bench reads the SOR field it solved (prepare, then extract_plan), whichever solver
    // the planner's parameters name: with the direct one (run's default) as with multigrid.
    const World w = generate_world("random", 1);
    for (const FieldSolver solver : {FieldSolver::Direct, FieldSolver::Multigrid}) {
        UgvPlannerParams p;
        p.radius_m = 0.45;
        p.solver = solver;
        FieldBenchParams b;
        b.max_updates = 12;
        const FieldBenchResult r = run_field_bench(w, p, b);
        EXPECT_EQ(r.updates, 12) << to_string(solver) << ": " << r.stop_reason;
        EXPECT_TRUE(r.stop_reason.empty()) << r.stop_reason;
        EXPECT_TRUE(r.fields_agree);
        EXPECT_GT(r.final_progress, 0.2);
        EXPECT_GT(r.spreading_mean_iterations, 0.0);
    }
}

}  // namespace coex
