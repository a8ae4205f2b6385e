// `tenon plan --commands` with a robot attaches each step's path; `tenon
// path FILE --step N` plans one step alone; exit codes and determinism.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Outcome Tenon(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(getpid());
  const std::string out = (dir / ("tenon_motion_out." + tag)).string(), err = (dir / ("tenon_motion_err." + tag)).string();
  const std::string command = std::string(TENON_BINARY) + " " + args + " </dev/null >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

std::string Data(const std::string& name) { return std::string(TENON_SOURCE_DIR) + "/tests/data/motion/" + name; }

TEST(MotionCli, PlanCommandsAttachesAPathToEveryStep) {
  const Outcome r = Tenon("plan " + Data("cell.yaml") + " --commands --json --answers no");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["steps"].size(), 2u);
  for (const auto& s : j["steps"]) {
    ASSERT_TRUE(s.contains("path")) << s.dump();
    EXPECT_GE(s["path"].size(), 2u);
    EXPECT_EQ(s["path"].size(), s["held"].size());
    EXPECT_EQ(s["path"].front(), s["joints_at"]["pick"]);
    EXPECT_EQ(s["path"].back(), s["joints_at"]["pre_insert"]);
    EXPECT_EQ(s["approach"].back(), s["joints_at"]["final"]);
    EXPECT_EQ(s["path"][0].size(), 6u);
  }
  // Byte-identical on a second run.
  EXPECT_EQ(Tenon("plan " + Data("cell.yaml") + " --commands --json --answers no").out, r.out);
  // The text names the paths too.
  const Outcome text = Tenon("plan " + Data("cell.yaml") + " --commands --answers no");
  EXPECT_NE(text.out.find("paths:\nstep 1:"), std::string::npos) << text.out;
}

TEST(MotionCli, PathOfOneStep) {
  const Outcome r = Tenon("path " + Data("pillar.yaml") + " --step 1 --json --answers no");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "found");
  EXPECT_EQ(j["step"], 1);
  EXPECT_GE(j["path"].size(), 2u);
}

TEST(MotionCli, AWallIsNamedAndExitIsOne) {
  const Outcome plan = Tenon("plan " + Data("wall.yaml") + " --answers no");
  EXPECT_EQ(plan.status, 1);
  EXPECT_NE(plan.err.find("wall"), std::string::npos) << plan.err;
  const Outcome path = Tenon("path " + Data("wall.yaml") + " --step 1 --json --answers no");
  EXPECT_EQ(path.status, 1);
  const nlohmann::json j = nlohmann::json::parse(path.out);
  EXPECT_EQ(j["status"], "infeasible");
  const auto& obstacles = j["obstacles"];
  EXPECT_NE(std::find(obstacles.begin(), obstacles.end(), "wall"), obstacles.end()) << path.out;
}

TEST(MotionCli, BadStepOrNoArmIsBadInput) {
  EXPECT_EQ(Tenon("path " + Data("cell.yaml") + " --step 3 --answers no").status, 2);
  EXPECT_EQ(Tenon("path " + Data("cell.yaml") + " --step 0 --answers no").status, 2);
  const Outcome r = Tenon("path " + std::string(TENON_SOURCE_DIR) + "/examples/huber.yaml --step 1 --answers no");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no robot arm"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

// Issue 11 item 6 through the command: each bad robot section of the corpus
// (tests/data/bad, whose messages the loader's test checks) exits 2 from
// `tenon plan --commands` and `tenon path`, before any planning, with the
// place (file:line:col) and the key of the robot section, and no output.
TEST(MotionCli, BadRobotSectionExitsTwoLocated) {
  const std::pair<const char*, const char*> files[] = {
      {"119-dh-not-finite.yaml", "robot.arm.dh[1].d: must be a finite number"},
      {"120-dh-limits-reversed.yaml", "robot.arm.dh[0].limits: the range is empty"},
      {"121-unknown-arm.yaml", "robot.arm: unknown arm `kuka-kr6`"},
      {"122-base-not-rigid.yaml", "robot.base.matrix: not a rigid transform"},
      {"123-base-quaternion-not-unit.yaml", "robot.base.rotation: not a unit quaternion"},
  };
  for (const auto& [name, message] : files) {
    const std::string file = std::string(TENON_SOURCE_DIR) + "/tests/data/bad/" + name;
    for (const std::string& command : {"plan " + file + " --commands", "path " + file + " --step 1"}) {
      SCOPED_TRACE(command);
      const Outcome r = Tenon(command + " --answers no");
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
      // "error: FILE:LINE:COL: robot...."
      const std::string located = "error: " + file + ":";
      ASSERT_EQ(r.err.rfind(located, 0), 0u) << r.err;
      std::size_t at = located.size();
      for (int field = 0; field < 2; ++field) {
        const std::size_t digits = r.err.find_first_not_of("0123456789", at);
        ASSERT_NE(digits, at) << "line and column: " << r.err;
        ASSERT_EQ(r.err[digits], ':') << r.err;
        at = digits + 1;
      }
      EXPECT_EQ(r.err.compare(at, std::string(message).size() + 1, " " + std::string(message)), 0) << r.err;
    }
  }
}

TEST(MotionCli, PlanPrintsTheOrderItAddedWhenATaskClearsTheWay) {
  // In the file's order the spacer stands where the fingers must go to pick
  // the peg; task 2 moves it away, so the search adds "2 before 1".
  const Outcome r = Tenon("plan " + Data("reorder.yaml") + " --commands --json --trace --answers no");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["sequence"], nlohmann::json::parse("[2, 1]"));
  ASSERT_TRUE(j.contains("added_order")) << r.out;
  ASSERT_EQ(j["added_order"].size(), 1u) << r.out;
  // The precedence with why: the blocked goal, its features, the parts in
  // the way and the rejection, which the trace's line repeats.
  const nlohmann::json& added = j["added_order"][0];
  EXPECT_EQ(added["before"], 2);
  EXPECT_EQ(added["after"], 1);
  EXPECT_EQ(added["goal"], 1);
  EXPECT_EQ(added["mating"], nlohmann::json::parse(R"([["peg.tip", "block.bore"]])"));
  ASSERT_TRUE(added["obstacles"].is_array()) << added;
  EXPECT_NE(std::find(added["obstacles"].begin(), added["obstacles"].end(), "spacer"), added["obstacles"].end()) << added;
  const std::string reason = added["reason"].get<std::string>();
  EXPECT_EQ(reason.rfind("goal 1 (fit peg into block, peg.tip -> block.bore): ", 0), 0u) << reason;
  int lines = 0;
  for (const auto& line : j["trace"]) {
    const std::string text = line.get<std::string>();
    if (text.rfind("Order added: task 2 before task 1, because goal 1 (fit peg into block", 0) != 0) continue;
    ++lines;
    EXPECT_NE(text.find("spacer"), std::string::npos) << text;
    EXPECT_EQ(text, "Order added: task 2 before task 1, because " + reason + ".");
  }
  EXPECT_EQ(lines, 1) << r.out;
  // The text trace says the same; without --commands the robot's check
  // still runs (the arm is there) and adds the same order.
  const Outcome text = Tenon("plan " + Data("reorder.yaml") + " --commands --trace --answers no");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Order added: task 2 before task 1, because goal 1"), std::string::npos) << text.out;
  const Outcome plain = Tenon("plan " + Data("reorder.yaml") + " --json --answers no");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(plain.out)["added_order"], j["added_order"]) << plain.out;
  // Where the file's order holds, nothing is added and nothing is said.
  const Outcome held = Tenon("plan " + Data("cell.yaml") + " --commands --json --trace --answers no");
  ASSERT_EQ(held.status, 0) << held.err;
  const nlohmann::json h = nlohmann::json::parse(held.out);
  EXPECT_FALSE(h.contains("added_order")) << held.out;
  for (const auto& line : h["trace"]) EXPECT_EQ(line.get<std::string>().find("Order added"), std::string::npos);
}

}  // namespace

namespace {

TEST(MotionCli, ARegraspAddsItsCommandsAfterTheGraspAndItsTransferToTheStep) {
  // The peg lies upside down: put down on its side and grasped again.
  const std::string file = std::string(TENON_SOURCE_DIR) + "/examples/flipped-peg-cell.yaml";
  const Outcome r = Tenon("plan " + file + " --commands --json --answers no");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["steps"].size(), 1u);
  const nlohmann::json& s = j["steps"][0];
  ASSERT_TRUE(s.contains("regrasp")) << s.dump();
  std::vector<std::string> names;
  for (const auto& c : s["commands"]) names.push_back(c["command"]);
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4),
            (std::vector<std::string>{"grasp", "move", "release", "grasp"}));
  // The move puts the peg where the regrasp says; the second grasp is the
  // reachable one of the step's own reach.
  EXPECT_EQ(s["commands"][1]["pose"], s["regrasp"]["placement"]);
  nlohmann::json reached;
  for (const auto& g : s["reach"])
    if (g["reachable"]) reached = g["pose"];
  EXPECT_EQ(s["commands"][3]["gripper"]["pose"], reached);
  // The first transfer ends at the placement, the step's path starts there.
  const nlohmann::json& t = s["regrasp"]["transfer"];
  EXPECT_EQ(t["approach"].back(), t["joints_at"]["final"]);
  auto near = [](const nlohmann::json& a, const nlohmann::json& b) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a["position"][k].get<double>() - b["position"][k].get<double>()));
    return d < 1e-4;
  };
  EXPECT_TRUE(near(t["approach_held"].back(), s["regrasp"]["placement"])) << t["approach_held"].back().dump();
  EXPECT_TRUE(near(s["held"].front(), s["regrasp"]["placement"])) << s["held"].front().dump();
  // The text says so.
  const Outcome text = Tenon("plan " + file + " --commands --answers no");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("regrasp: put down on the table"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("from the placement:"), std::string::npos) << text.out;
}

TEST(MotionCli, TheTextCommandsListTheRegraspRightAfterTheGraspAsTheJsonDoes) {
  const std::string file = std::string(TENON_SOURCE_DIR) + "/examples/flipped-peg-cell.yaml";
  const Outcome json = Tenon("plan " + file + " --commands --json --answers no");
  ASSERT_EQ(json.status, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  const nlohmann::json& s = j["steps"][0];
  const Outcome text = Tenon("plan " + file + " --commands --answers no");
  ASSERT_EQ(text.status, 0) << text.err;
  // The step's command lines, from its first grasp on, up to the paths.
  const std::size_t begin = text.out.find("\n  grasp(");
  const std::size_t end = text.out.find("\npaths:");
  ASSERT_NE(begin, std::string::npos) << text.out;
  ASSERT_NE(end, std::string::npos) << text.out;
  std::istringstream lines(text.out.substr(begin + 1, end - begin));
  std::vector<std::string> names, all;
  for (std::string line; std::getline(lines, line);) {
    all.push_back(line);
    names.push_back(line.substr(2, line.find('(') - 2));
  }
  // Every command of the JSON, in its order, one line each.
  std::vector<std::string> expected;
  for (const auto& c : s["commands"]) expected.push_back(c["command"]);
  EXPECT_EQ(names, expected) << text.out;
  ASSERT_GE(all.size(), 4u);
  // The move names the placement of the JSON.
  const auto& p = s["regrasp"]["placement"]["position"];
  auto num = [](const nlohmann::json& x) {
    std::ostringstream os;
    os << x.get<double>();
    return os.str();
  };
  EXPECT_EQ(all[1].rfind("  move(peg, (" + num(p[0]) + ", " + num(p[1]) + ", " + num(p[2]) + "), rotation (", 0), 0u) << all[1];
  EXPECT_EQ(all[2], "  release(peg)");
  EXPECT_EQ(all[3].rfind(all[0] + "; again where it was put down", 0), 0u) << all[3];
}

}  // namespace
