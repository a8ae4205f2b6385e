// The `tenon` command (docs/cli.md). Results go to standard output,
// diagnostics to standard error; nothing is printed on stdout unless the
// command succeeds in producing an answer, or --json asks for a document
// that says what went wrong (docs/cli.md).

#include <CLI/CLI.hpp>
#include <glog/logging.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "execute.hpp"
#include "tenon/core/error.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 4;

/// `{"status": "error", "errors": [{"file", "line", "column", "message"}]}`
/// on stdout: a line and column of 0, and a file of "", where unknown.
void PrintJsonErrors(const std::vector<tenon::Diagnostic>& diagnostics, bool internal) {
  nlohmann::ordered_json errors = nlohmann::ordered_json::array();
  for (const tenon::Diagnostic& d : diagnostics)
    errors.push_back({{"file", d.location.file}, {"line", d.location.line}, {"column", d.location.column},
                      {"message", d.message}});
  nlohmann::ordered_json out = {{"status", "error"}, {"errors", errors}};
  if (internal) out["internal"] = true;
  std::cout << out.dump(2) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  // Ceres logs through glog: no log files, and nothing on stderr unless -v
  // asks (set again below once the flags are read).
  FLAGS_logtostderr = true;
  FLAGS_minloglevel = google::GLOG_FATAL;
  google::InitGoogleLogging(argc > 0 ? argv[0] : "tenon");

  CLI::App app{"tenon: a task-level robot planner for assembly operations", "tenon"};
  app.set_version_flag("--version", std::string("tenon ") + TENON_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  tenon::cli::Options options;
  std::vector<CLI::Option*> json_flags;

  // What every subcommand takes: the file, --json and -v.
  auto common = [&](CLI::App* sub) {
    sub->add_option("FILE", options.file, "workspace file (YAML or JSON); - reads standard input")->required();
    json_flags.push_back(sub->add_flag("--json", options.json, "print one JSON document"));
    sub->add_flag("-v,--verbose", options.verbose, "print the command's own diagnostics on stderr");
    sub->add_flag("--strict", options.strict, "treat the workspace file's warnings as errors (exit 2)");
  };
  // What the subcommands that plan take (plan, access).
  auto planning = [&](CLI::App* sub) {
    sub->add_flag("--trace", options.trace, "print the planner's reasoning step by step");
    sub->add_option("--answers", options.answers,
                    "how questions the rules cannot decide are answered: yes, no or ask (prompt)")
        ->check(CLI::IsMember({"yes", "no", "ask"}));
    sub->add_option("--search", options.search,
                    "search strategy: fast (conflict-directed, default) or chronological (the paper's)")
        ->check(CLI::IsMember({"fast", "chronological"}));
    sub->add_option("--geometry", options.geometry_flag,
                    "answer questions and check plans on the solid model of the subassembly: on (default) or off")
        ->check(CLI::IsMember({"on", "off"}));
    sub->add_option("--max-steps", options.max_steps, "give up (exit 3) after this many search steps")
        ->check(CLI::PositiveNumber);
  };

  CLI::App* validate = app.add_subcommand("validate", "Load and check a workspace file; print its object database");
  common(validate);

  CLI::App* plan = app.add_subcommand("plan", "Plan the tasks of a workspace file");
  common(plan);
  planning(plan);
  plan->add_flag("--commands", options.commands, "print each step's robot commands (docs/commands.md)");
  const auto fingers = [&](CLI::App* sub, const char* when) {
    sub->add_flag("--finger-clearance,!--no-finger-clearance", options.finger_clearance,
                  std::string(when) + "reject grasps whose fingers meet another part's material at the final pose or on "
                  "the last approach (on by default; --no-finger-clearance leaves the check out; docs/commands.md)");
  };
  fingers(plan, "with --commands: ");

  CLI::App* solve = app.add_subcommand("solve", "Find poses that satisfy the file's spatial relations");
  common(solve);

  CLI::App* access = app.add_subcommand("access", "Say whether a feature is accessible after N steps of the plan");
  common(access);
  access->add_option("--after", options.after, "number of plan steps executed first")->required()
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            int value = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (ec != std::errc() || end != text.data() + text.size() || value < 0)
              return "expected a number of steps, 0 or more, found " + text;
            return {};
          },
          "N"));
  access->add_option("--feature", options.feature, "OBJECT.FEATURE")->required();
  planning(access);

  CLI::App* view = app.add_subcommand("view", "Write the plan as one self-contained HTML page with a 3D view");
  common(view);
  planning(view);
  view->add_option("-o,--output", options.output, "the page to write (default plan.html)");

  CLI::App* export_ = app.add_subcommand("export", "Write the subassembly after N steps as a .glb, .stl or .off file");
  common(export_);
  planning(export_);
  export_->add_option("--after", options.after, "number of plan steps executed first")->required()
      ->check(CLI::NonNegativeNumber);
  export_->add_option("-o,--output", options.output, "the file to write: .glb, .stl or .off")->required();

  std::string family;
  std::uint64_t seed = 0;
  int size = 3;
  CLI::App* generate = app.add_subcommand("generate", "Write a random workspace of a family (docs/cli.md)");
  generate->add_option("FAMILY", family, "plates-and-pegs, staples, bolts, mixed, symmetric, pigeonholes or clutter")->required();
  generate->add_option("--seed", seed, "the random seed")->required();
  generate->add_option("--size", size, "moving parts (1 to 200; default 3)");
  generate->add_option("-o,--output", options.output, "the file to write (default: standard output)");

  int jobs = 1;
  bool list_runs = false;
  long run_index = -1;
  CLI::App* bench = app.add_subcommand("bench", "Run plan, access and commands over a suite of generated workspaces");
  bench->add_option("SUITE", options.file, "the suite (YAML)")->required();
  bench->add_option("-j,--jobs", jobs, "runs at once (default 1)");
  bench->add_option("-o,--output", options.output, "the JSON lines to write; plots beside them");
  bench->add_flag("--list", list_runs, "print the suite's runs, one JSON line each");
  bench->add_option("--run", run_index, "run only the run of this index (0-based) and print its line")
      ->check(CLI::NonNegativeNumber);
  long run_count = 1;
  bench->add_option("--count", run_count, "with --run I: run the N runs from I (a chunk), -j at once")
      ->check(CLI::PositiveNumber);
  bench->add_flag("-v,--verbose", options.verbose, "print the command's own diagnostics on stderr");

  CLI::App* path = app.add_subcommand("path", "Plan the robot's motion for one step of the plan (docs/motion.md)");
  common(path);
  planning(path);
  path->add_option("--step", options.step, "the plan step, from 1")->required()->check(CLI::PositiveNumber);

  CLI::App* execute = app.add_subcommand("execute", "Run the plan on a simulated robot, with faults and repairs (docs/execution.md)");
  common(execute);
  planning(execute);
  fingers(execute, "");
  tenon::cli::ExecuteArgs execute_args;
  CLI::Option* faults_flag = execute->add_option("--faults", execute_args.faults, "faults to inject, a YAML file");
  CLI::Option* rate_flag =
      execute->add_option("--fault-rate", execute_args.fault_rate, "faults at random: the chance that a command fails, in [0, 1]")
          ->excludes(faults_flag);
  execute->add_option("--seed", execute_args.seed, "seed of the simulated errors and random faults");
  execute->add_option("--trials", execute_args.trials, "run N seeds and print the success rates")->check(CLI::PositiveNumber);

  // With --json on the command line (as far as CLI11 read it), failures
  // are one JSON document on stdout too.
  auto wants_json = [&] {
    return options.json || std::any_of(json_flags.begin(), json_flags.end(), [](CLI::Option* o) { return o->count() > 0; });
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    // A first word that is no subcommand is named, with the subcommands.
    std::string names;
    bool known = false;
    for (CLI::App* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known |= argc > 1 && sub->check_name(argv[1]);
    }
    if (argc > 1 && argv[1][0] != '-' && !known) {
      message = std::string("unknown subcommand `") + argv[1] + "` (the subcommands are " + names + ")";
    }
    std::cerr << "error: " << message << "\n" << "run `tenon --help` for usage\n";
    if (wants_json()) PrintJsonErrors({tenon::Diagnostic{{}, message}}, false);
    return kExitBadInput;
  }

  options.geometry = options.geometry_flag != "off";
  if (options.verbose) FLAGS_minloglevel = google::GLOG_WARNING;
  try {
    if (validate->parsed()) return tenon::cli::Validate(options);
    if (plan->parsed()) return tenon::cli::Plan(options);
    if (solve->parsed()) return tenon::cli::Solve(options);
    if (access->parsed()) return tenon::cli::Access(options);
    if (view->parsed()) return tenon::cli::View(options);
    if (export_->parsed()) return tenon::cli::Export(options);
    if (generate->parsed()) return tenon::cli::Generate(options, family, seed, size);
    if (bench->parsed()) return tenon::cli::Bench(options, jobs, list_runs, run_index, run_count);
    if (path->parsed()) return tenon::cli::Path(options);
    if (execute->parsed()) {
      execute_args.rate_given = rate_flag->count() > 0;
      return tenon::cli::Execute(options, execute_args);
    }
  } catch (const tenon::InvalidInput& e) {
    std::cerr << e.what() << "\n";
    if (options.json) PrintJsonErrors(e.diagnostics(), false);
    return kExitBadInput;
  } catch (const std::exception& e) {
    // Not a user error: report it rather than crash.
    std::cerr << "error: internal: " << e.what() << "\n";
    if (options.json) PrintJsonErrors({tenon::Diagnostic{{}, std::string("internal: ") + e.what()}}, true);
    return kExitInternal;
  }
  return kExitBadInput;
}
