// `tenon plan --commands` and its finger-clearance flags.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "commands_test_support.hpp"

namespace {

using tenon::commands::kWell;
using tenon::commands::Replace;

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
TEST(CommandsCli, TheFingerCheckIsOnByDefaultAndBothFlagsWork) {
  const std::string file = Write(Replace(kWell, "WELL", "14"));
  const Outcome plain = Tenon("plan " + file + " --commands");
  EXPECT_EQ(plain.status, 1) << plain.out;
  EXPECT_NE(plain.out.find("fingers hit ring"), std::string::npos) << plain.out;
  const Outcome on = Tenon("plan " + file + " --commands --finger-clearance");
  EXPECT_EQ(on.status, 1) << on.out;
  EXPECT_EQ(on.out, plain.out);
  const Outcome off = Tenon("plan " + file + " --commands --no-finger-clearance");
  EXPECT_EQ(off.status, 0) << off.out;
  EXPECT_NE(off.out.find("grasp(peg"), std::string::npos) << off.out;
  std::filesystem::remove(file);
}

// A grasp's reason says which checks ran: with the check left out it does
// not claim the fingers clear of the other parts.
TEST(CommandsCli, AGraspsReasonSaysWhetherTheFingersWereChecked) {
  const std::string file = std::string(TENON_SOURCE_DIR) + "/examples/huber.yaml";
  const Outcome on = Tenon("plan " + file + " --commands --json");
  const Outcome off = Tenon("plan " + file + " --commands --json --no-finger-clearance");
  ASSERT_EQ(on.status, 0) << on.out;
  ASSERT_EQ(off.status, 0) << off.out;
  EXPECT_NE(on.out.find("fingers clear of the other parts"), std::string::npos) << on.out;
  EXPECT_EQ(on.out.find("not checked"), std::string::npos) << on.out;
  EXPECT_EQ(off.out.find("fingers clear of the other parts"), std::string::npos) << off.out;
  EXPECT_NE(off.out.find("the fingers' clearance of the other parts not checked"), std::string::npos) << off.out;
}

// The paper's three examples plan their commands with the check on (the
// default): a grasp in every step.
TEST(CommandsCli, TheExamplesFingersAreCheckedAndClear) {
  for (const auto& [name, steps] : {std::pair<const char*, std::size_t>{"huber", 3}, {"arbib", 2}, {"torras", 3}}) {
    const Outcome r = Tenon("plan " + std::string(TENON_SOURCE_DIR) + "/examples/" + name + ".yaml --commands --json");
    EXPECT_EQ(r.status, 0) << name << "\n" << r.out;
    std::size_t grasps = 0;
    for (std::size_t at = r.out.find("\"command\": \"grasp\""); at != std::string::npos; at = r.out.find("\"command\": \"grasp\"", at + 1)) ++grasps;
    EXPECT_EQ(grasps, steps) << name << "\n" << r.out;
  }
}

// Every generated family that plans plans its commands with the check on
// (the default): a generated peg, staple or headed bolt has a body above
// its shafts, which rests on the plate's top at the final pose, so the
// fingers on its sides are clear of the plate. (With shafts running back
// into the body, the whole part sank into the plate and every grasp cut
// into it: "fingers hit plate at the final pose".)
TEST(CommandsCli, GeneratedPartsAreHeldClearOfThePlate) {
  const std::string file = (std::filesystem::temp_directory_path() / ("tenon_commands_cli_gen." + std::to_string(getpid()) + ".yaml")).string();
  for (const char* family : {"plates-and-pegs", "staples", "bolts", "mixed", "symmetric", "clutter"}) {
    for (const char* size : {"3", "8"}) {
      const Outcome g = Tenon(std::string("generate ") + family + " --seed 1 --size " + size + " -o " + file);
      ASSERT_EQ(g.status, 0) << family << "\n" << g.out;
      const Outcome r = Tenon("plan " + file + " --commands --finger-clearance");
      EXPECT_EQ(r.status, 0) << family << " " << size << "\n" << r.out.substr(0, 2000);
      EXPECT_EQ(r.out.find("fingers hit"), std::string::npos) << family << " " << size;
      std::size_t steps = 0, grasps = 0;
      for (std::size_t at = r.out.find("\nstep "); at != std::string::npos; at = r.out.find("\nstep ", at + 1)) ++steps;
      for (std::size_t at = r.out.find("grasp("); at != std::string::npos; at = r.out.find("grasp(", at + 1)) ++grasps;
      EXPECT_GT(steps, 0u) << family << " " << size;
      EXPECT_EQ(grasps, steps) << family << " " << size;
    }
  }
  std::filesystem::remove(file);
}

// Two pins no grasp may touch, for two holes: the step's nogood is found
// under either hole, with one reason, which the explanation gives once.
TEST(CommandsCli, AReasonSharedByNogoodsIsSaidOnce) {
  const Outcome r = Tenon("plan " + std::string(TENON_SOURCE_DIR) + "/tests/data/planner/pins-not-to-be-touched.yaml --commands");
  EXPECT_EQ(r.status, 1) << r.out;
  const std::string reason = "step 1 (task 1: fit pin1 into plate): no feasible grasp";
  const std::string first = r.out.substr(0, r.out.find('\n', r.out.find("no combination")));
  std::size_t count = 0;
  for (std::size_t at = first.find(reason); at != std::string::npos; at = first.find(reason, at + 1)) ++count;
  EXPECT_EQ(count, 1u) << first;
  EXPECT_NE(first.find("a finger touches pin1.end"), std::string::npos) << first;
}

// Both pads across one feature (here the body): the text names it once.
TEST(CommandsCli, TheGraspLineNamesEachTouchedFeatureOnce) {
  const Outcome r = Tenon("plan " + std::string(TENON_SOURCE_DIR) + "/tests/data/planner/dowel-pins.yaml --commands");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(") on pin1.body; opening"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("pin1.body, pin1.body"), std::string::npos) << r.out;
}

}  // namespace
