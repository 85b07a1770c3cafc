#include "TebTestSupport.h"

#include "kinonav/common/InputError.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebTask.h"

#include <gtest/gtest.h>

namespace kinonav::test {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TebConfig, SetParsesEveryKindAndNamesBadValues) {
  TebConfig c;
  c.set("dt_ref", "0.25");
  c.set("no_inner_iterations", "7");
  c.set("model", "diff");
  c.set("linear_solver", "dense_schur");
  EXPECT_EQ(c.solver, TebSolver::Band);  // the default
  c.set("solver", "ceres");
  EXPECT_EQ(c.solver, TebSolver::Ceres);
  EXPECT_NE(messageOf([&] { c.set("solver", "gauss"); }).find("expected one of band, ceres"), std::string::npos);
  EXPECT_EQ(c.dt_ref, 0.25);
  EXPECT_EQ(c.no_inner_iterations, 7);
  EXPECT_EQ(c.model, TebModel::Diff);
  EXPECT_EQ(c.linear_solver, TebLinearSolver::DenseSchur);
  EXPECT_NE(messageOf([&] { c.set("dt_ref", "fast", "cli"); }).find("cli: field 'dt_ref'"), std::string::npos);
  EXPECT_NE(messageOf([&] { c.set("no_inner_iterations", "2.5"); }).find("integer"), std::string::npos);
  EXPECT_NE(messageOf([&] { c.set("model", "tank"); }).find("expected one of"), std::string::npos);
  EXPECT_NE(messageOf([&] { c.set("max_speed", "1"); }).find("unknown TEB parameter"), std::string::npos);
  for (const auto& name : TebConfig::parameterNames()) EXPECT_FALSE(name.empty());
}

TEST(TebConfig, ValidateNamesTheField) {
  TebConfig c;
  EXPECT_NO_THROW(c.validate());
  c.dt_hysteresis = 0.5;
  EXPECT_NE(messageOf([&] { c.validate("x.yaml"); }).find("x.yaml: field 'dt_hysteresis'"), std::string::npos);
  c = TebConfig{};
  c.weight_optimaltime = 0.0;
  EXPECT_NE(messageOf([&] { c.validate(); }).find("weight_optimaltime"), std::string::npos);
  c = TebConfig{};
  c.weight_obstacle = -1.0;
  EXPECT_NE(messageOf([&] { c.validate(); }).find("weight_obstacle"), std::string::npos);
  c = TebConfig{};
  c.set("initial_trust_region", "1e8");
  c.set("final_trust_region", "0");
  EXPECT_EQ(c.initial_trust_region, 1e8);
  EXPECT_NE(messageOf([&] { c.validate(); }).find("final_trust_region"), std::string::npos);
}

TEST(TebConfig, FromYaml) {
  TempDir dir("tebconfig");
  const std::string good = dir.write("teb.yaml", "dt_ref: 0.2\ndt_hysteresis: 0.05\nmodel: omni\n");
  const TebConfig c = TebConfig::fromYaml(good);
  EXPECT_EQ(c.dt_ref, 0.2);
  EXPECT_EQ(c.model, TebModel::Omni);
  const std::string bad = dir.write("bad.yaml", "dt_ref: 0.2\nspeed: 3\n");
  EXPECT_NE(messageOf([&] { TebConfig::fromYaml(bad); }).find("bad.yaml: field 'speed'"), std::string::npos);
}

TEST(TebTask, ParseViaPoint) {
  const ViaPoint a = TebTask::parseViaPoint("1.5,-2");
  EXPECT_EQ(a.x, 1.5);
  EXPECT_EQ(a.y, -2.0);
  EXPECT_FALSE(a.yaw.has_value());
  const ViaPoint b = TebTask::parseViaPoint("1,2,1.57,2");
  EXPECT_EQ(*b.yaw, 1.57);
  EXPECT_EQ(b.dwell, 2.0);
  for (const char* bad : {"1", "1,2,3,4,5", "1,x", "1,2,", "1,2,0,-1", ""})
    EXPECT_NE(messageOf([&] { TebTask::parseViaPoint(bad); }).find("--via"), std::string::npos) << bad;
}

}  // namespace
}  // namespace kinonav::test
