// The `tenon` command as users run it: exit codes, output streams, JSON
// (docs/cli.md).

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <cctype>
#include <string>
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

/// Runs `tenon ARGS` with no terminal on standard input.
Outcome Tenon(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  // ctest runs tests in parallel processes: each gets its own files.
  const std::string tag = std::to_string(getpid());
  const std::string out = (dir / ("tenon_cli_out." + tag)).string(), err = (dir / ("tenon_cli_err." + tag)).string();
  const std::string command = std::string(TENON_BINARY) + " " + args + " </dev/null >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

/// Runs `cd DIR && tenon ARGS < INPUT`: standard input from a file.
Outcome TenonIn(const std::string& dir, const std::string& args, const std::string& input) {
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(getpid());
  const std::string out = (tmp / ("tenon_cli_out." + tag)).string(), err = (tmp / ("tenon_cli_err." + tag)).string();
  const std::string command =
      "cd " + dir + " && " + std::string(TENON_BINARY) + " " + args + " <" + input + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

std::string Example(const std::string& name) { return std::string(TENON_SOURCE_DIR) + "/examples/" + name; }

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;  // the same text each time: parallel writers agree
  return path.string();
}

}  // namespace

TEST(Cli, VersionAndHelp) {
  const Outcome v = Tenon("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("tenon 0."), std::string::npos) << v.out;
  const Outcome h = Tenon("--help");
  EXPECT_EQ(h.status, 0);
  for (const char* sub : {"validate", "plan", "solve", "access"}) EXPECT_NE(h.out.find(sub), std::string::npos) << sub;
  EXPECT_EQ(Tenon("plan --help").status, 0);
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(Tenon("").status, 2);
  EXPECT_EQ(Tenon("frobnicate x").status, 2);
  const Outcome r = Tenon("plan " + Example("huber.yaml") + " --answers maybe");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("error:"), std::string::npos);
  for (const char* flag : {"--geometry maybe", "--search sideways", "--max-steps 0"}) {
    const Outcome bad = Tenon("plan " + Example("huber.yaml") + " " + flag);
    EXPECT_EQ(bad.status, 2) << flag;
    EXPECT_TRUE(bad.out.empty()) << flag;
    EXPECT_NE(bad.err.find("error: --" + std::string(flag).substr(2, std::string(flag).find(' ') - 2)), std::string::npos)
        << flag << ": " << bad.err;
  }
}

TEST(Cli, ValidatePrintsTheObjectDatabase) {
  const Outcome r = Tenon("validate " + Example("torras.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("4 objects, 16 features"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("part-h.h3  cylindrical-hole  diameter 0.5 depth 1"), std::string::npos);
  EXPECT_NE(r.out.find("Feature graph"), std::string::npos);
  EXPECT_NE(r.out.find("part-h.h1: inclusive h2, h3, h4, h5, h6, h7"), std::string::npos);
  const Outcome j = Tenon("validate --json " + Example("arbib.yaml"));
  ASSERT_EQ(j.status, 0);
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["objects"]["part-e"]["features"]["e2"]["relations"]["encompassing"], "e1");
}

TEST(Cli, BadInputExitsTwoWithLocatedMessageAndNoOutput) {
  const std::string path = WriteTemp("tenon_cli_bad.yaml", "tenon: 1\nobjects:\n  a: {size: [1, 1, 1], shape: [x]}\n");
  const Outcome r = Tenon("validate " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("error: " + path + ":3:"), std::string::npos) << r.err;
  const Outcome p = Tenon("plan " + path);
  EXPECT_EQ(p.status, 2);
  EXPECT_TRUE(p.out.empty());
  const Outcome missing = Tenon("validate /nonexistent/file.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("error: /nonexistent/file.yaml: cannot read"), std::string::npos) << missing.err;
}

TEST(Cli, PlyMeshWithAnIntegerCoordinateExitsTwoNamingObjectAndFile) {
  // The mesh fuzzer's crash (exit 139 before the fix): the mesh is checked
  // before CGAL reads it, and the error points at the object.
  const std::string mesh = std::string(TENON_SOURCE_DIR) + "/tests/data/meshes/integer_coordinate.ply";
  const std::string path = WriteTemp("tenon_cli_ply.yaml",
                                     "tenon: 1\nobjects:\n  peg:\n    mesh: " + mesh +
                                         "\n    features:\n      end: {type: cylindrical-shaft, diameter: 1, height: 1}\n"
                                         "  block:\n    size: [4, 4, 4]\n    features:\n"
                                         "      hole: {type: cylindrical-hole, diameter: 2, depth: 2}\n"
                                         "tasks: [fit peg into block]\n");
  const Outcome r = Tenon("plan " + path);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("error: " + path + ":3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("object peg: mesh"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vertex coordinate 'z' must be a float or double"), std::string::npos) << r.err;
}

TEST(Cli, PlanJsonFollowsTheSpec) {
  const Outcome r = Tenon("plan --json --geometry off --answers yes " + Example("huber.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["status"], "planned");
  EXPECT_EQ(doc["sequence"], nlohmann::json::array({1, 2, 3}));
  EXPECT_EQ(doc["goals"][0]["operation"], "fit");
  EXPECT_EQ(doc["goals"][0]["mating"][0][0], "part-b.b1");
  EXPECT_EQ(doc["goals"][0]["mating"][0][1], "part-a.a3");
  EXPECT_NEAR(doc["goals"][0]["confidence"].get<double>(), 0.8333, 1e-4);
  EXPECT_EQ(doc["goals"][0]["alternatives"], 2);
  EXPECT_EQ(doc["questions"][0]["answer"], "yes");
  EXPECT_EQ(doc["questions"][0]["by"], "default");
  EXPECT_FALSE(doc.contains("trace"));
  const Outcome t = Tenon("plan --json --trace --answers yes " + Example("huber.yaml"));
  EXPECT_TRUE(nlohmann::json::parse(t.out)["trace"].is_array());
}

TEST(Cli, UnansweredQuestionWithoutTerminalExitsThree) {
  const Outcome r = Tenon("plan --geometry off " + Example("huber.yaml"));
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("part-a.a4"), std::string::npos) << r.err;
}

TEST(Cli, ImpossibleTasksExitOneNamingGoalsAndFeatures) {
  const std::string path = WriteTemp("tenon_cli_impossible.yaml", R"(tenon: 1
objects:
  plate:
    size: [4, 2, 1]
    features:
      h1: {type: cylindrical-hole, diameter: 1, depth: 1, center: [-1, 0, 0.5]}
      h2: {type: cylindrical-hole, diameter: 1, depth: 1, center: [1, 0, 0.5]}
  p1: {size: [2, 1, 1], features: {s: {type: cylindrical-shaft, diameter: 1, height: 2}}}
  p2: {size: [2, 1, 1], features: {s: {type: cylindrical-shaft, diameter: 1, height: 2}}}
  p3: {size: [2, 1, 1], features: {s: {type: cylindrical-shaft, diameter: 1, height: 2}}}
tasks: [fit p1 into plate, fit p2 into plate, fit p3 into plate]
)");
  for (const char* search : {"fast", "chronological"}) {
    const Outcome r = Tenon(std::string("plan --json --search ") + search + " " + path);
    EXPECT_EQ(r.status, 1) << search << r.err;
    const auto doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc["status"], "infeasible");
    const std::string why = doc["explanation"];
    EXPECT_NE(why.find("plate.h1"), std::string::npos) << why;
    EXPECT_NE(why.find("fit p3 into plate"), std::string::npos) << why;
  }
  const Outcome budget = Tenon("plan --search chronological --max-steps 2 " + path);
  EXPECT_EQ(budget.status, 3);
  EXPECT_NE(budget.err.find("budget"), std::string::npos);
}

TEST(Cli, SameInputSameOutputByteForByte) {
  const Outcome a = Tenon("plan --trace " + Example("torras.yaml"));
  const Outcome b = Tenon("plan --trace " + Example("torras.yaml"));
  ASSERT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);
  EXPECT_FALSE(a.out.empty());
}

TEST(Cli, PlanAnswersHubersQuestionByGeometry) {
  const Outcome r = Tenon("plan --json " + Example("huber.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["questions"][0]["by"], "geometry");
  EXPECT_EQ(doc["questions"][0]["answer"], "yes");
  // Without the model the question has nobody to answer it.
  EXPECT_EQ(Tenon("plan --geometry off " + Example("huber.yaml")).status, 3);
}

TEST(Cli, AccessSaysWhatBlocksAFeature) {
  const Outcome a = Tenon("access --json --after 1 --feature part-a.a4 " + Example("huber.yaml"));
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["accessible"], true);
  const Outcome b = Tenon("access --json --after 1 --feature part-e.e2 " + Example("arbib.yaml"));
  ASSERT_EQ(b.status, 0) << b.err;
  const auto doc = nlohmann::json::parse(b.out);
  EXPECT_EQ(doc["accessible"], false);
  EXPECT_EQ(doc["blocked_by"], nlohmann::json::array({"part-f"}));
  EXPECT_EQ(Tenon("access --after 0 --feature part-e.e2 " + Example("arbib.yaml")).status, 0);
  const Outcome bad = Tenon("access --after 1 --feature part-e.nothing " + Example("arbib.yaml"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--feature part-e.nothing: no such feature"), std::string::npos) << bad.err;
  EXPECT_EQ(Tenon("access --after 9 --feature part-e.e2 " + Example("arbib.yaml")).status, 2);
}

TEST(Cli, SolveFindsPosesAndNamesTheFreedomLeft) {
  const Outcome r = Tenon("solve --json " + Example("peg-in-block.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["status"], "solved");
  EXPECT_EQ(doc["dof"]["peg"], 1);
  EXPECT_NEAR(doc["poses"]["peg"]["position"][2].get<double>(), 10.0, 1e-6);
  EXPECT_EQ(doc["poses"]["peg"]["matrix"][3], nlohmann::json::array({0.0, 0.0, 0.0, 1.0}));
  EXPECT_NE(doc["free_motions"]["peg"][0].get<std::string>().find("rotation about (0, 0, 1)"), std::string::npos);
  EXPECT_FALSE(doc.contains("conflicts"));
}

TEST(Cli, SolveNamesContradictoryRelations) {
  std::ifstream in(Example("peg-in-block.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string path = WriteTemp("tenon_cli_conflict.yaml", text + "  - {against: [peg.collar, block.top], offset: 3}\n");
  const Outcome r = Tenon("solve --json " + path);
  EXPECT_EQ(r.status, 1) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["status"], "inconsistent");
  EXPECT_EQ(doc["conflicts"], nlohmann::json::array({1, 2}));
  EXPECT_NE(r.err.find("relation 2 (against: peg.collar block.top)"), std::string::npos) << r.err;
}

TEST(Cli, JsonIsOneDocumentOnBadInputAndUsageErrors) {
  const std::string path = WriteTemp("tenon_cli_bad_json.yaml", "tenon: 1\nobjects:\n  a: {size: [1, 1, 1], shape: [x]}\n");
  for (const char* sub : {"validate", "plan", "solve"}) {
    const Outcome r = Tenon(std::string(sub) + " --json " + path);
    EXPECT_EQ(r.status, 2) << sub;
    const auto doc = nlohmann::json::parse(r.out);  // exactly one document
    EXPECT_EQ(doc["status"], "error") << sub;
    ASSERT_FALSE(doc["errors"].empty()) << sub;
    const auto& e = doc["errors"][0];
    EXPECT_EQ(e["file"], path);
    EXPECT_EQ(e["line"], 3);
    EXPECT_GT(e["column"].get<int>(), 0);
    EXPECT_FALSE(e["message"].get<std::string>().empty());
    EXPECT_NE(r.err.find("error: " + path + ":3:"), std::string::npos) << r.err;  // stderr as without --json
  }
  const Outcome missing = Tenon("access --json --after 0 --feature a.b /nonexistent/file.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(nlohmann::json::parse(missing.out)["errors"][0]["file"], "/nonexistent/file.yaml");
  const Outcome no_feature = Tenon("access --json --after 1 --feature part-e.nothing " + Example("arbib.yaml"));
  EXPECT_EQ(no_feature.status, 2);
  EXPECT_NE(nlohmann::json::parse(no_feature.out)["errors"][0]["message"].get<std::string>().find("no such feature"),
            std::string::npos);
  // Usage errors once CLI11 has read --json.
  const Outcome usage = Tenon("plan --json --answers maybe " + Example("huber.yaml"));
  EXPECT_EQ(usage.status, 2);
  const auto doc = nlohmann::json::parse(usage.out);
  EXPECT_EQ(doc["status"], "error");
  EXPECT_NE(doc["errors"][0]["message"].get<std::string>().find("--answers"), std::string::npos);
  EXPECT_EQ(Tenon("plan --json").status, 2);
  EXPECT_EQ(nlohmann::json::parse(Tenon("plan --json").out)["status"], "error");
}

TEST(Cli, AccessJsonSaysWhenThePlanGivesNoVerdict) {
  const std::string path = WriteTemp("tenon_cli_access_impossible.yaml", R"(tenon: 1
objects:
  plate:
    size: [4, 2, 1]
    features:
      h1: {type: cylindrical-hole, diameter: 1, depth: 1, center: [-1, 0, 0.5]}
  p1: {size: [2, 1, 1], features: {s: {type: cylindrical-shaft, diameter: 1, height: 2}}}
  p2: {size: [2, 1, 1], features: {s: {type: cylindrical-shaft, diameter: 1, height: 2}}}
tasks: [fit p1 into plate, fit p2 into plate]
)");
  const Outcome r = Tenon("access --json --after 0 --feature plate.h1 " + path);
  EXPECT_EQ(r.status, 1) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["status"], "infeasible");
  EXPECT_TRUE(doc["accessible"].is_null());
  EXPECT_NE(doc["explanation"].get<std::string>().find("plate.h1"), std::string::npos) << doc;
  EXPECT_NE(r.err.find("infeasible:"), std::string::npos);
  const Outcome text = Tenon("access --after 0 --feature plate.h1 " + path);
  EXPECT_EQ(text.status, 1);
  EXPECT_TRUE(text.out.empty()) << text.out;  // human-readable: the reason on stderr only
  // Huber's question with nobody to answer it: undecided.
  const Outcome u = Tenon("access --json --geometry off --after 1 --feature part-a.a4 " + Example("huber.yaml"));
  EXPECT_EQ(u.status, 3) << u.err;
  EXPECT_EQ(nlohmann::json::parse(u.out)["status"], "undecided");
  const Outcome ok = Tenon("access --json --after 1 --feature part-a.a4 " + Example("huber.yaml"));
  EXPECT_EQ(nlohmann::json::parse(ok.out)["status"], "answered");
}

TEST(Cli, NoThirdPartyOutputOnStderr) {
  // A hole at the end of the doubles makes Ceres' minimiser fail its steps,
  // which glog used to print ("Logging before InitGoogleLogging", E... lines).
  const std::string far = WriteTemp("tenon_cli_far.yaml", R"(tenon: 1
objects:
  base:
    size: [40, 40, 20]
    fixed: true
    features:
      far: {type: cylindrical-hole, diameter: 10, depth: 15, center: [1e9, 0, 10], normal: h-axis}
      near: {type: cylindrical-hole, diameter: 10, depth: 15, center: [0, 0, 10], normal: h-axis}
  peg:
    size: [30, 16, 16]
    features:
      tip: {type: cylindrical-shaft, diameter: 9.8, height: 15, center: [0, 0, 0], normal: neg-h-axis}
relations:
  - coincident: [peg.tip, base.far]
  - coincident: [peg.tip, base.near]
)");
  const std::vector<std::string> runs = {
      "plan " + Example("huber.yaml"),          "plan " + Example("arbib.yaml"),
      "plan " + Example("torras.yaml"),         "plan --json --trace " + Example("huber.yaml"),
      "solve " + Example("peg-in-block.yaml"),  "solve " + far,
      "solve --json " + far,                    "access --after 1 --feature part-e.e2 " + Example("arbib.yaml"),
  };
  for (const std::string& args : runs) {
    const Outcome r = Tenon(args);
    EXPECT_LE(r.status, 1) << args;
    for (const char* noise : {"InitGoogleLogging", "CHOLMOD", "trust_region", "levenberg_marquardt", ".cc:"}) {
      EXPECT_EQ(r.err.find(noise), std::string::npos) << args << ": " << r.err;
      EXPECT_EQ(r.out.find(noise), std::string::npos) << args;
    }
    // A glog line starts with its level and a date: E20261215 ...
    for (std::size_t at = 0; at < r.err.size(); at = r.err.find('\n', at) + 1) {
      const bool glog = r.err.size() > at + 9 && std::string("IWEF").find(r.err[at]) != std::string::npos &&
                        std::isdigit(static_cast<unsigned char>(r.err[at + 1])) &&
                        std::isdigit(static_cast<unsigned char>(r.err[at + 8]));
      EXPECT_FALSE(glog) << args << ": " << r.err.substr(at, 80);
      if (r.err.find('\n', at) == std::string::npos) break;
    }
  }
  const Outcome quiet = Tenon("solve " + far);
  // The file's warnings (a centre outside its part's box, parts overlapping
  // where they start) come first; then the answer, and no noise.
  EXPECT_NE(quiet.err.find("\ninconsistent: relation 0 (coincident: peg.tip base.far)"), std::string::npos) << quiet.err;
  // Our own diagnostics are behind -v.
  const Outcome v = Tenon("plan -v --geometry off --answers yes " + Example("arbib.yaml"));
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.err.find("tenon: plan planned: 2 candidates tried"), std::string::npos) << v.err;
  EXPECT_EQ(Tenon("plan --geometry off --answers yes " + Example("arbib.yaml")).err, "");
}

TEST(Cli, PlanAndAccessTakeTheSameFlags) {
  for (const char* flags : {"--geometry off --answers yes", "--geometry on", "--max-steps 1000", "--search chronological"}) {
    const Outcome r = Tenon(std::string("access --json --after 1 --feature part-a.a4 ") + flags + " " + Example("huber.yaml"));
    EXPECT_EQ(r.status, 0) << flags << ": " << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["accessible"], true) << flags;
  }
  const Outcome traced = Tenon("access --trace --after 1 --feature part-a.a4 " + Example("huber.yaml"));
  EXPECT_EQ(traced.status, 0) << traced.err;
  EXPECT_EQ(traced.out.rfind("Program Input\nList of Goals\n  1 : (FIT PART-B IN PART-A)\n", 0), 0u) << traced.out;
  EXPECT_NE(traced.out.find("part-a.a4 is accessible after 1 step"), std::string::npos);
  const Outcome json_trace = Tenon("access --json --trace --after 1 --feature part-a.a4 " + Example("huber.yaml"));
  EXPECT_TRUE(nlohmann::json::parse(json_trace.out)["trace"].is_array());
  const Outcome budget = Tenon("access --max-steps 1 --search chronological --after 0 --feature part-h.h5 " + Example("torras.yaml"));
  EXPECT_EQ(budget.status, 3) << budget.err;
  const Outcome bad = Tenon("access --geometry maybe --after 1 --feature part-a.a4 " + Example("huber.yaml"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("error: --geometry"), std::string::npos) << bad.err;
}

TEST(Cli, FeatureIsMatchedAsTasksMatchNames) {
  const Outcome r = Tenon("access --after 1 --feature PART-A.A4 " + Example("huber.yaml"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "part-a.a4 is accessible after 1 step of the plan\n");
  const Outcome no_object = Tenon("access --after 1 --feature part-z.a4 " + Example("huber.yaml"));
  EXPECT_EQ(no_object.status, 2);
  EXPECT_NE(no_object.err.find("no object named `part-z`"), std::string::npos) << no_object.err;
}

TEST(Cli, DashReadsTheWorkspaceFromStandardInput) {
  const std::string examples = std::string(TENON_SOURCE_DIR) + "/examples";
  // Huber's mesh path is relative: from standard input it is read from the current directory.
  const Outcome plan = TenonIn(examples, "plan --json -", "huber.yaml");
  EXPECT_EQ(plan.status, 0) << plan.err;
  EXPECT_EQ(nlohmann::json::parse(plan.out)["sequence"], nlohmann::json::array({1, 2, 3}));
  EXPECT_EQ(plan.out, Tenon("plan --json " + Example("huber.yaml")).out);
  const Outcome v = TenonIn(examples, "validate -", "torras.yaml");
  EXPECT_EQ(v.status, 0) << v.err;
  EXPECT_EQ(v.out.rfind("<stdin>: valid; 4 objects", 0), 0u) << v.out;
  EXPECT_EQ(TenonIn(examples, "solve -", "peg-in-block.yaml").status, 0);
  EXPECT_EQ(TenonIn(examples, "access --after 1 --feature part-a.a4 -", "huber.yaml").status, 0);
  const std::string bad = WriteTemp("tenon_cli_bad_stdin.yaml", "tenon: 1\nobjects:\n  a: {size: [1, 1, 1], shape: [x]}\n");
  const Outcome e = TenonIn(examples, "validate -", bad);
  EXPECT_EQ(e.status, 2);
  EXPECT_TRUE(e.out.empty());
  EXPECT_NE(e.err.find("error: <stdin>:3:"), std::string::npos) << e.err;
  const Outcome j = TenonIn(examples, "validate --json -", bad);
  EXPECT_EQ(nlohmann::json::parse(j.out)["errors"][0]["file"], "<stdin>");
}

TEST(Cli, SummaryLinesCountInTheSingularAndLeaveOutNoTurn) {
  const Outcome huber = Tenon("plan " + Example("huber.yaml"));
  ASSERT_EQ(huber.status, 0) << huber.err;
  EXPECT_NE(huber.out.find("(confidence 0.5, 1 alternative, turn 1170 deg; tied with part-d.d2 -> part-b.b3)"),
            std::string::npos)
      << huber.out;
  EXPECT_NE(huber.out.find("(confidence 0.833333, 2 alternatives, rotate up to 180 deg)"), std::string::npos) << huber.out;
  // Arbib's parts are round: any angle goes, and no "rotate up to 0 deg".
  const Outcome arbib = Tenon("plan " + Example("arbib.yaml"));
  ASSERT_EQ(arbib.status, 0) << arbib.err;
  EXPECT_EQ(arbib.out.find("rotate up to 0 deg"), std::string::npos) << arbib.out;
  EXPECT_NE(arbib.out.find("(confidence 0.25, 3 alternatives; tied with "), std::string::npos) << arbib.out;
  const Outcome solve = Tenon("solve " + Example("peg-in-block.yaml"));
  EXPECT_NE(solve.out.find(", 1 degree of freedom\n"), std::string::npos) << solve.out;
}

TEST(Cli, PlanReportsTiesPinsAndProfileRejections) {
  const std::string data = std::string(TENON_SOURCE_DIR) + "/tests/data/planner/";
  const Outcome pen = Tenon("plan --json " + data + "pen.yaml");
  ASSERT_EQ(pen.status, 0) << pen.err;
  const nlohmann::json doc = nlohmann::json::parse(pen.out);
  EXPECT_EQ(doc["goals"][0]["tied_with"], nlohmann::json::parse(R"([[["refill.rear", "barrel.bore"]]])"));
  const Outcome text = Tenon("plan " + data + "pen.yaml");
  EXPECT_NE(text.out.find("; tied with refill.rear -> barrel.bore)"), std::string::npos) << text.out;
  // No tie: no key.
  const Outcome pinned = Tenon("plan --json " + data + "pen-pinned.yaml");
  ASSERT_EQ(pinned.status, 0) << pinned.err;
  EXPECT_FALSE(nlohmann::json::parse(pinned.out)["goals"][0].contains("tied_with"));
  const Outcome unknown = Tenon("plan " + data + "pen-unknown-feature.yaml");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_TRUE(unknown.out.empty());
  EXPECT_NE(unknown.err.find("pen-unknown-feature.yaml:39:5: task 1"), std::string::npos) << unknown.err;
  const Outcome slot = Tenon("plan " + data + "pin-in-slot.yaml");
  EXPECT_EQ(slot.status, 1);
  EXPECT_NE(slot.err.find("cannot pass plate.slot"), std::string::npos) << slot.err;
}
