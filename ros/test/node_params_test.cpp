#include "coexplore_ros/node_params.hpp"

#include <gtest/gtest.h>

#include "coexplore/util/error.hpp"

namespace coex::ros1 {

TEST(NodeParams, TheTeamIsNamedAsRunNamesItUnlessNamesAreGiven) {
    NodeParams p;
    p.ugvs = 2;
    p.uavs = 1;
    const SimConfig c;
    std::vector<TeamMember> t = team_of(p, c);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].name, "ugv1");
    EXPECT_EQ(t[2].name, "uav");
    EXPECT_EQ(t[2].kind, VehicleKind::Aerial);
    p.ugv_names = "husky,jackal";
    p.uav_names = "crazyflie";
    t = team_of(p, c);
    EXPECT_EQ(t[0].name, "husky");
    EXPECT_EQ(t[1].name, "jackal");
    EXPECT_EQ(t[2].name, "crazyflie");
    p.mode = "ugv";  // no UAV: its names would be one too many
    EXPECT_THROW(team_of(p, c), InputError);
    p.uav_names.clear();
    EXPECT_EQ(team_of(p, c).size(), 2u);
}

TEST(NodeParams, BadNamesAreRefused) {
    NodeParams p;
    const SimConfig c;
    p.ugv_names = "a,b";  // two names, one UGV
    EXPECT_THROW(team_of(p, c), InputError);
    p.ugv_names = "9lives";
    EXPECT_THROW(team_of(p, c), InputError);
    p.ugv_names = "robot";
    p.uav_names = "robot";
    EXPECT_THROW(team_of(p, c), InputError);
}

}  // namespace coex::ros1
