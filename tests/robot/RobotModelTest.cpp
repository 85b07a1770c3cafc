#include "kinonav/common/InputError.h"
#include "kinonav/robot/RobotModel.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace kinonav;

TEST(RobotModel, JueyingMiniMatchesTableI) {
  const RobotModel r = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  EXPECT_EQ(r.name, "jueying_mini");
  EXPECT_DOUBLE_EQ(r.max_vel_x, 0.75);
  EXPECT_DOUBLE_EQ(r.max_vel_x_backwards, 0.10);
  EXPECT_DOUBLE_EQ(r.max_vel_y, 0.20);
  EXPECT_DOUBLE_EQ(r.max_vel_theta, 0.70);
  EXPECT_DOUBLE_EQ(r.acc_lim_x, 1.00);
  EXPECT_DOUBLE_EQ(r.acc_lim_y, 0.17);
  EXPECT_DOUBLE_EQ(r.acc_lim_theta, 0.52);
  EXPECT_TRUE(r.isOmnidirectional());
  EXPECT_NEAR(r.inscribedRadius(), 0.20, 1e-12);
  EXPECT_NEAR(r.circumscribedRadius(), std::hypot(0.30, 0.20), 1e-12);
}

TEST(RobotModel, EveryShippedRobotLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("robots"))) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(RobotModel::fromYaml(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 5);
  EXPECT_FALSE(RobotModel::fromYaml(test::sourcePath("robots/jueying_mini_diff.yaml")).isOmnidirectional());
  EXPECT_TRUE(RobotModel::fromYaml(test::sourcePath("robots/point.yaml")).isPoint());
}

TEST(RobotModel, FootprintTransform) {
  RobotModel r = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  const auto w = r.footprintAt(1.0, 2.0, M_PI / 2);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_NEAR(w[0].x(), 1.0 - 0.20, 1e-12);  // body (0.3, 0.2) rotated 90 deg -> (-0.2, 0.3)
  EXPECT_NEAR(w[0].y(), 2.0 + 0.30, 1e-12);
}

struct BadRobotCase {
  const char* name;
  const char* yaml;
  const char* expected;  // substring of the message
};

class BadRobot : public ::testing::TestWithParam<BadRobotCase> {};

TEST_P(BadRobot, IsRejectedWithFieldName) {
  test::TempDir dir("robot");
  const std::string path = dir.write("r.yaml", GetParam().yaml);
  try {
    RobotModel::fromYaml(path);
    FAIL() << "accepted: " << GetParam().yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(GetParam().expected), std::string::npos) << msg;
  }
}

#define BASE "name: r\nmax_vel_x_backwards: 0.1\nmax_vel_y: 0.2\nmax_vel_theta: 0.7\nacc_lim_y: 0.2\nacc_lim_theta: 0.5\n"
INSTANTIATE_TEST_SUITE_P(
    Cases, BadRobot,
    ::testing::Values(
        BadRobotCase{"missing", BASE "acc_lim_x: 1\n", "field 'max_vel_x': missing"},
        BadRobotCase{"negative", BASE "max_vel_x: -1\nacc_lim_x: 1\n", "field 'max_vel_x': must be >= 0"},
        BadRobotCase{"nan", BASE "max_vel_x: .nan\nacc_lim_x: 1\n", "field 'max_vel_x': expected a finite number"},
        BadRobotCase{"type", BASE "max_vel_x: [1]\nacc_lim_x: 1\n", "field 'max_vel_x': expected a finite number"},
        BadRobotCase{"zero", BASE "max_vel_x: 0\nacc_lim_x: 1\n", "field 'max_vel_x': must be > 0"},
        BadRobotCase{"unknown", BASE "max_vel_x: 1\nacc_lim_x: 1\nmax_speed: 3\n", "unknown field(s): max_speed"},
        BadRobotCase{"origin outside", BASE "max_vel_x: 1\nacc_lim_x: 1\nfootprint: [[1,1],[2,1],[2,2]]\n",
                     "field 'footprint': the body origin"},
        BadRobotCase{"two vertices", BASE "max_vel_x: 1\nacc_lim_x: 1\nfootprint: [[1,1],[-1,-1]]\n",
                     "at least 3 vertices"},
        BadRobotCase{"crossing", BASE "max_vel_x: 1\nacc_lim_x: 1\nfootprint: [[2,1],[-1,-1],[1,-1],[-1,1]]\n",
                     "edges cross"},
        BadRobotCase{"sign", BASE "max_vel_x: 1\nacc_lim_x: 1\ndriver: {sign: {vx: 2}}\n", "field 'driver.sign.vx'"},
        BadRobotCase{"empty", "", "file is empty"}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (auto& c : n)
        if (!isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });
