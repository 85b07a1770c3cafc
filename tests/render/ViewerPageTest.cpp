// The viewer page writer: the JSON island parses back to the data (also with "</script>", "<!--"
// and non-ASCII in strings), nothing in the data can end the island, the page is self-contained
// (no external script, style or image), the costmap's run-length encoding decodes to the cell
// costs, trajectories carry the body-frame values of eq. 22, and a plan without a solution is
// marked as such.

#include "kinonav/common/AtomicFile.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/render/PlanView.h"
#include "kinonav/render/ViewerData.h"
#include "kinonav/render/ViewerMap.h"
#include "kinonav/render/ViewerPage.h"
#include "kinonav/robot/RobotModel.h"

#include "ProgramRun.h"
#include "BoxRobot.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace kinonav {
namespace {

const std::string kIslandOpen = "<script type=\"application/json\" id=\"kinonav-data\">";

/// The text between the island's opening tag and the first "</script" after it.
std::string island(const std::string& page) {
  const auto open = page.find(kIslandOpen);
  EXPECT_NE(open, std::string::npos);
  const auto start = open + kIslandOpen.size();
  const auto end = page.find("</script", start);
  EXPECT_NE(end, std::string::npos);
  return page.substr(start, end - start);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

OccupancyGrid gridWithWall() {
  OccupancyGrid g(40, 30, 0.1, -1.0, 2.0);
  for (int cy = 5; cy < 25; ++cy) g.set(20, cy, CellState::Occupied);
  for (int cx = 0; cx < 6; ++cx) g.set(cx, 29, CellState::Unknown);
  return g;
}

TEST(ViewerPage, EscapedJsonIsTheSameValueWithoutAngleBracketsOrAmpersands) {
  const nlohmann::json data = {{"kind", "plan"},
                               {"title", "a </script><script>alert(1)</script> & <!-- b -->"},
                               {"reason", "</SCRIPT >"},
                               {"unicode", "yaw ψ, λ_c, \u2028 line separator"},
                               {"nested", {{"list", {1, 2.5, "x<y>z"}}}}};
  const std::string escaped = escapeJsonForScript(data.dump());
  EXPECT_EQ(escaped.find('<'), std::string::npos);
  EXPECT_EQ(escaped.find('>'), std::string::npos);
  EXPECT_EQ(escaped.find('&'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(escaped), data);
}

TEST(ViewerPage, IslandParsesBackAndScriptEndTagsInDataCannotCloseIt) {
  const nlohmann::json data = {{"kind", "run"}, {"title", "x</script>y"}, {"detail", "<!--</script "}};
  const std::string page = viewerPageHtml(data.dump(), "run </title> & \"quoted\"");
  EXPECT_EQ(nlohmann::json::parse(island(page)), data);
  // The page's own scripts only: the island and the viewer script, each closed once.
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_EQ(count(page, "<script"), 2u);
  EXPECT_NE(page.find("<title>run &lt;/title&gt; &amp; &quot;quoted&quot;</title>"), std::string::npos);
  // No placeholder is left and the viewer's script and style are inline.
  EXPECT_EQ(page.find("{{"), std::string::npos);
  EXPECT_NE(page.find("window.kinonavViewer"), std::string::npos);
  EXPECT_NE(page.find("<style>"), std::string::npos);
}

TEST(ViewerPage, PageIsSelfContained) {
  const std::string page = viewerPageHtml("{\"kind\":\"plan\"}", "t");
  for (const char* external : {"src=", "href=", "http://", "https://", "@import", "url("})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
}

TEST(ViewerPage, WritesTheFileWhole) {
  test::TempDir dir("viewer_page");
  const std::string path = dir.path() + "/view.html";
  writeViewerPage(path, "{\"kind\":\"benchmark\",\"title\":\"b\"}", "b");
  EXPECT_EQ(nlohmann::json::parse(island(test::readFile(path)))["kind"], "benchmark");
}

TEST(ViewerMap, CostLevelsKeepTheNav2ClassesAndRoundInflatedCostsDown) {
  for (int c = 0; c <= 255; ++c) {
    const int level = viewerCostLevel(static_cast<std::uint8_t>(c));
    if (c == 0 || c >= 253) {
      EXPECT_EQ(level, c);
    } else {
      EXPECT_GE(level, 1) << c;
      EXPECT_LE(level, c) << c;
      EXPECT_GT(level + 16, c) << c;
      EXPECT_LE(level, 252) << c;
    }
  }
}

TEST(ViewerMap, RunLengthEncodingDecodesToTheInputOnRandomData) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> values(rng() % 300);
    std::uint8_t v = 0;
    for (auto& x : values) {
      if (rng() % 4 == 0) v = static_cast<std::uint8_t>(rng() % 4 == 0 ? 254 : rng() % 256);
      x = v;
    }
    const std::vector<int> rle = runLengthEncode(values);
    ASSERT_EQ(rle.size() % 2, 0u);
    std::vector<std::uint8_t> decoded;
    for (std::size_t i = 0; i < rle.size(); i += 2) {
      ASSERT_GT(rle[i + 1], 0);
      if (i > 0) {
        EXPECT_NE(rle[i], rle[i - 2]) << "adjacent runs of the same value";
      }
      decoded.insert(decoded.end(), static_cast<std::size_t>(rle[i + 1]), static_cast<std::uint8_t>(rle[i]));
    }
    EXPECT_EQ(decoded, values);
  }
}

TEST(ViewerMap, JsonDecodesToEveryCellsCostLevelBottomRowFirst) {
  CostmapParams params;
  params.unknown_is_obstacle = false;  // unknown cells keep Nav2's 255
  const Costmap costmap(gridWithWall(), test::boxRobot(), params);
  const nlohmann::json j = nlohmann::json::parse(viewerMapJson(costmap));
  EXPECT_EQ(j["width"], 40);
  EXPECT_EQ(j["height"], 30);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["origin"][0].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j["origin"][1].get<double>(), 2.0);
  std::vector<int> cells;
  const auto& rle = j["rle"];
  for (std::size_t i = 0; i < rle.size(); i += 2)
    cells.insert(cells.end(), rle[i + 1].get<std::size_t>(), rle[i].get<int>());
  ASSERT_EQ(cells.size(), 40u * 30u);
  std::size_t lethal = 0, unknown = 0, inflated = 0;
  for (int cy = 0; cy < 30; ++cy)
    for (int cx = 0; cx < 40; ++cx) {
      const int got = cells[static_cast<std::size_t>(cy) * 40 + cx];
      EXPECT_EQ(got, viewerCostLevel(costmap.cellCost(cx, cy))) << cx << "," << cy;
      lethal += got == 254, unknown += got == 255, inflated += got > 0 && got < 253;
    }
  EXPECT_EQ(lethal, 20u);   // the wall
  EXPECT_EQ(unknown, 6u);   // the top row's unknown cells
  EXPECT_GT(inflated, 0u);  // around the wall
}

TEST(ViewerData, TrajectoryColumnsCarryBodyFrameVelocityAndAcceleration) {
  Trajectory traj;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    TrajectorySample s;
    s.t = 0.1 * i;
    s.x = u(rng), s.y = u(rng), s.yaw = 3.0 * u(rng);
    s.vx = u(rng), s.vy = u(rng), s.wz = u(rng), s.ax = u(rng), s.ay = u(rng);
    traj.append(s);
  }
  const nlohmann::json j = nlohmann::json::parse(viewerTrajectoryJson(traj));
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const TrajectorySample& s = traj.samples()[i];
    // Body frame: the world vector rotated by -yaw (eq. 22), checked through its inverse.
    const double bvx = j["bvx"][i], bvy = j["bvy"][i], bax = j["bax"][i], bay = j["bay"][i];
    EXPECT_NEAR(std::cos(s.yaw) * bvx - std::sin(s.yaw) * bvy, s.vx, 2e-4);
    EXPECT_NEAR(std::sin(s.yaw) * bvx + std::cos(s.yaw) * bvy, s.vy, 2e-4);
    EXPECT_NEAR(std::cos(s.yaw) * bax - std::sin(s.yaw) * bay, s.ax, 2e-4);
    EXPECT_NEAR(std::sin(s.yaw) * bax + std::cos(s.yaw) * bay, s.ay, 2e-4);
    EXPECT_NEAR(j["speed"][i].get<double>(), std::hypot(s.vx, s.vy), 1e-4);
    EXPECT_NEAR(j["x"][i].get<double>(), s.x, 5e-5);
    EXPECT_NEAR(j["t"][i].get<double>(), s.t, 5e-5);
  }
  // Yaw acceleration: central differences of wz inside, one-sided at the ends.
  const auto& w = traj.samples();
  EXPECT_NEAR(j["dwz"][10].get<double>(), (w[11].wz - w[9].wz) / 0.2, 1e-3);
  EXPECT_NEAR(j["dwz"][0].get<double>(), (w[1].wz - w[0].wz) / 0.1, 1e-3);
}

TEST(ViewerData, NonFiniteValuesBecomeNullNotInvalidJson) {
  Trajectory traj;
  TrajectorySample s;
  s.vx = std::nan("");
  traj.append(s);
  const std::string text = viewerTrajectoryJson(traj);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::parse(text)["vx"][0].is_null());
}

TEST(ViewerData, RobotCarriesFootprintAndTebLimitNames) {
  const nlohmann::json j = nlohmann::json::parse(viewerRobotJson(test::boxRobot()));
  EXPECT_EQ(j["footprint"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["limits"]["max_vel_x_backwards"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["limits"]["acc_lim_y"].get<double>(), 0.5);
  RobotModel disc = test::boxRobot();
  disc.footprint.clear();
  disc.footprint_radius = 0.25;
  const nlohmann::json d = nlohmann::json::parse(viewerRobotJson(disc));
  ASSERT_EQ(d["footprint"].size(), 16u);
  for (const auto& p : d["footprint"]) EXPECT_NEAR(std::hypot(p[0].get<double>(), p[1].get<double>()), 0.25, 1e-12);
}

TEST(PlanView, PlanWithoutSolutionIsMarkedAndStillHasTheQuery) {
  const Costmap costmap(gridWithWall(), test::boxRobot());
  const RobotModel robot = test::boxRobot();
  PlanViewInput input;
  input.costmap = &costmap;
  input.robot = &robot;
  input.start = {0.0, 3.0};
  input.goal = {2.5, 3.0, 0.5};
  input.status = "no solution";
  input.reason = "time limit </script>";
  const nlohmann::json j = nlohmann::json::parse(island(viewerPageHtml(planViewJson(input), "failed")));
  EXPECT_EQ(j["kind"], "plan");
  EXPECT_EQ(j["status"], "no solution");
  EXPECT_EQ(j["reason"], "time limit </script>");
  EXPECT_TRUE(j["trajectory"].is_null());
  EXPECT_TRUE(j["summary"].is_null());
  EXPECT_EQ(j["goal"].size(), 3u);
  EXPECT_EQ(j["map"]["width"], 40);
  EXPECT_THROW(planViewJson(PlanViewInput{}), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
