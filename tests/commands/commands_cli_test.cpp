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
TEST(CommandsCli, TheFingerCheckIsOffByDefaultAndBothFlagsWork) {
  const std::string file = Write(Replace(kWell, "WELL", "14"));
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

// The paper's three examples plan their commands with the check on: a
// grasp in every step.
TEST(CommandsCli, TheExamplesFingersAreCheckedAndClear) {
  for (const auto& [name, steps] : {std::pair<const char*, std::size_t>{"huber", 3}, {"arbib", 2}, {"torras", 3}}) {
    const Outcome r = Tenon("plan " + std::string(TENON_SOURCE_DIR) + "/examples/" + name + ".yaml --commands --finger-clearance --json");
    EXPECT_EQ(r.status, 0) << name << "\n" << r.out;
    std::size_t grasps = 0;
    for (std::size_t at = r.out.find("\"command\": \"grasp\""); at != std::string::npos; at = r.out.find("\"command\": \"grasp\"", at + 1)) ++grasps;
    EXPECT_EQ(grasps, steps) << name << "\n" << r.out;
  }
}

}  // namespace
