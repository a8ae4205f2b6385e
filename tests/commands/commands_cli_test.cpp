// `tenon plan --commands` and its finger-clearance flags.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

struct Outcome {
  int status = -1;
  std::string out;
};

Outcome Tenon(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string out = (dir / ("tenon_commands_cli." + std::to_string(getpid()))).string();
  const int raw = std::system((std::string(TENON_BINARY) + " " + args + " </dev/null >" + out + " 2>&1").c_str());
  std::ifstream in(out);
  Outcome r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}};
  std::filesystem::remove(out);
  return r;
}

std::string Write(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("tenon_commands_cli." + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

// A collar that ends inside a ring's 14 well: fingers 2 thick around the 12
// collar cut into the ring's wall.
constexpr const char* kTight = R"(tenon: 1
units: mm
objects:
  block:
    size: [100, 100, 20]
    fixed: true
    pose: {position: [0, 0, 10]}
    features:
      bore: {type: cylindrical-hole, diameter: 10, depth: 10, center: [0, 0, 10], normal: h-axis, chamfer: 1}
  ring:
    shape: cylinder
    size: [100, 100, 30]
    fixed: true
    pose: {position: [0, 0, 35]}
    features:
      well: {type: cylindrical-hole, diameter: 14, depth: 30, center: [0, 0, 15], normal: h-axis}
  peg:
    shape: rod
    size: [12, 12, 10]
    pose: {position: [150, 0, 6], rotation: [0.7071067811865476, 0, 0.7071067811865476, 0]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.98, height: 15, center: [0, 0, 20], normal: h-axis}
      collar: {type: cylindrical-surface, diameter: 12, height: 10, center: [0, 0, 0], normal: h-axis}
robot:
  gripper: {opening: [0, 40], finger: [4, 2, 10], force: [5, 140]}
  accuracy: {position: 0.2, angle: 0.1}
tasks:
  - fit peg into block
)";

TEST(CommandsCli, TheFingerCheckIsOffByDefaultAndBothFlagsWork) {
  const std::string file = Write(kTight);
  const Outcome on = Tenon("plan " + file + " --commands --finger-clearance");
  EXPECT_EQ(on.status, 1) << on.out;
  EXPECT_NE(on.out.find("fingers hit ring"), std::string::npos) << on.out;
  const Outcome plain = Tenon("plan " + file + " --commands");
  EXPECT_EQ(plain.status, 0) << plain.out;
  EXPECT_NE(plain.out.find("grasp(peg"), std::string::npos) << plain.out;
  const Outcome off = Tenon("plan " + file + " --commands --no-finger-clearance");
  EXPECT_EQ(off.status, 0) << off.out;
  EXPECT_EQ(off.out, plain.out);
  std::filesystem::remove(file);
}

TEST(CommandsCli, HubersFingersAreCheckedAndClear) {
  const Outcome r = Tenon("plan " + std::string(TENON_SOURCE_DIR) + "/examples/huber.yaml --commands --json --finger-clearance");
  EXPECT_EQ(r.status, 0) << r.out;
  // A grasp in each of the three steps.
  std::size_t grasps = 0;
  for (std::size_t at = r.out.find("\"command\": \"grasp\""); at != std::string::npos; at = r.out.find("\"command\": \"grasp\"", at + 1)) ++grasps;
  EXPECT_EQ(grasps, 3u) << r.out;
}

}  // namespace
