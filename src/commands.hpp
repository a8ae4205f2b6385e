#pragma once
// The subcommands of `tenon`, each returning its exit status
// (docs/cli.md): 0 answered, 1 proved impossible, 2 bad input,
// 3 undecided. Bad input is raised as tenon::InvalidInput.
// docs/cli.md is the reference of what is here.

#include <cstdint>
#include <string>
#include <vector>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/pipeline/pipeline.hpp"
#include "tenon/planner/planner.hpp"

namespace tenon::motion {
struct StepPath;
}  // namespace tenon::motion

namespace tenon::cli {

struct Options {
  std::string file;
  bool json = false;
  bool trace = false;
  std::string answers;  ///< "", "yes", "no" or "ask"
  std::string search = "fast";
  long max_steps = 0;   ///< 0: the planner's default budget
  bool geometry = true; ///< answer questions and check plans on the solid model
  std::string geometry_flag = "on";
  int after = 0;
  std::string feature;
  bool verbose = false;  ///< -v: the command's own diagnostics on stderr
  bool strict = false;   ///< --strict: the file's warnings are errors (exit 2)
  bool commands = false;  ///< plan: print each step's robot commands (docs/commands.md)
  bool finger_clearance = true;  ///< plan --commands: check the fingers' clearance on the solid model (on by default; --no-finger-clearance: off)
  std::string output;     ///< view, export: -o, the file written
  int step = 0;           ///< path: the plan step (1-based)
  bool robot_paths = true;  ///< plan: check each step's reach and path when the robot has an arm
};

/// Reads the workspace named by `options.file`; `-` reads standard input,
/// named `<stdin>` in messages, its mesh paths relative to the current
/// directory. Throws InvalidInput.
Workspace LoadInput(const Options& options);

/// With -v, writes `tenon: TEXT` on stderr; otherwise nothing.
void Diagnose(const Options& options, const std::string& text);

/// Milliseconds since the process started (for -v).
double ElapsedMs();

/// Plans a loaded workspace with the command's options through the one
/// pipeline (tenon/pipeline): `model` (may be null) answers questions and
/// checks the plan on the solid model; with --commands the commands'
/// feasibility checks it and the outcome holds the refinement; with a robot
/// arm (and options.robot_paths) the robot's reach and paths check it too,
/// and the outcome holds the step paths.
pipeline::Outcome RunPipeline(const Workspace& ws, const Options& options, const assembly::GeometricModel* model);
/// The plan alone of `RunPipeline`.
planner::PlanResult RunPlanner(const Workspace& ws, const Options& options, const assembly::GeometricModel* model);
/// The exit status of a planning outcome.
int ExitStatus(planner::PlanStatus status);

int Validate(const Options& options);
int Plan(const Options& options);
int Solve(const Options& options);
int Access(const Options& options);
int View(const Options& options);    // view.cpp
int Export(const Options& options);  // export.cpp
int Generate(const Options& options, const std::string& family, std::uint64_t seed, int size);  // generate.cpp
/// bench.cpp: `options.file` is the suite; `list` prints its runs, `run`
/// >= 0 runs only that one.
int Bench(const Options& options, int jobs, bool list, long run, long count = 1);
int Path(const Options& options);

}  // namespace tenon::cli
