// `tenon execute` from the command line: exit statuses, the located
// rejections, the JSON document, --trials.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Output {
  int status = -1;
  std::string out, err;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Output Tenon(const std::string& args, const std::string& faults = "") {
  const std::string dir = ::testing::TempDir();
  // ctest runs the tests in parallel processes: each gets its own files.
  const std::string tag = std::to_string(getpid());
  const std::string out = dir + "/execute_out." + tag, err = dir + "/execute_err." + tag,
                    file = dir + "/faults-" + tag + "/faults.yaml";
  if (!faults.empty()) {
    std::filesystem::create_directories(dir + "/faults-" + tag);
    std::ofstream(file) << faults;
  }
  std::string command = std::string(TENON_BINARY) + " execute " + args;
  if (!faults.empty()) command += " --faults " + file;
  command += " --answers no </dev/null >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(out), Slurp(err)};
}

TEST(ExecuteCli, HuberWithAJamEndsAssembledAndTheLogExplainsTheRepair) {
  const Output o = Tenon("examples/huber.yaml --json", "- {step: 1, command: insert, fault: jam}\n");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["status"], "assembled");
  EXPECT_EQ(j["repairs"], 1);
  bool explained = false;
  for (const auto& e : j["events"])
    if (e["command"] == "insert" && e["feedback"]["result"] == "failure") {
      EXPECT_TRUE(e["feedback"].contains("inserted"));
      explained = e.contains("repair") && e["repair"].get<std::string>().find("compliance") != std::string::npos;
    }
  EXPECT_TRUE(explained);
  EXPECT_TRUE(j["plan"].contains("steps"));
  EXPECT_TRUE(j["state"].contains("part-a"));
}

TEST(ExecuteCli, NoAlternativeExitsOneWithTheReason) {
  // The hole that the third part of Torras's plan needs first.
  const Output plan = Tenon("examples/torras.yaml --json");
  ASSERT_EQ(plan.status, 0) << plan.err;
  const auto j = nlohmann::json::parse(plan.out);
  const std::string hole = j["plan"]["goals"][2]["mating"][0][1];
  const Output o = Tenon("examples/torras.yaml", "- {step: 3, fault: blocked-feature, feature: " + hole + "}\n");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("step 3"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(hole), std::string::npos) << o.err;
  EXPECT_NE(o.out.find("status: failed"), std::string::npos);
}

TEST(ExecuteCli, BadFaultsAndRatesExitTwoLocated) {
  const Output step = Tenon("examples/huber.yaml", "- {step: 7, command: insert, fault: jam}\n");
  EXPECT_EQ(step.status, 2);
  EXPECT_NE(step.err.find("faults.yaml:1:10"), std::string::npos) << step.err;
  EXPECT_TRUE(step.out.empty());
  const Output kind = Tenon("examples/huber.yaml", "- {step: 1, command: insert, fault: melt}\n");
  EXPECT_EQ(kind.status, 2);
  EXPECT_NE(kind.err.find("unknown fault"), std::string::npos) << kind.err;
  const Output rate = Tenon("examples/huber.yaml --fault-rate 1.5 --seed 3");
  EXPECT_EQ(rate.status, 2);
  EXPECT_NE(rate.err.find("outside [0, 1]"), std::string::npos) << rate.err;
  const Output negative = Tenon("examples/huber.yaml --fault-rate -0.1");
  EXPECT_EQ(negative.status, 2) << negative.err;
  // The fingers' clearance is a flag: a value it cannot take is named.
  const Output flag = Tenon("examples/huber.yaml --finger-clearance=maybe");
  EXPECT_EQ(flag.status, 2) << flag.err;
  EXPECT_NE(flag.err.find("--finger-clearance"), std::string::npos) << flag.err;
  EXPECT_NE(flag.err.find("maybe"), std::string::npos) << flag.err;
  EXPECT_TRUE(flag.out.empty()) << flag.out;
}

TEST(ExecuteCli, TrialsCountRunsWithAndWithoutReplanning) {
  const Output o = Tenon("examples/huber.yaml --fault-rate 0.1 --seed 5 --trials 40 --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["trials"], 40);
  EXPECT_LE(j["assembled_without_replanning"].get<int>(), j["assembled"].get<int>());
  EXPECT_LT(j["assembled_without_replanning"].get<int>(), 40) << "no fault struck in 40 runs at rate 0.1";
  EXPECT_FALSE(j["failures_by_kind"].empty());
  EXPECT_FALSE(j["repairs_by_kind"].empty());
  // The same again, byte for byte.
  EXPECT_EQ(Tenon("examples/huber.yaml --fault-rate 0.1 --seed 5 --trials 40 --json").out, o.out);
}

}  // namespace
