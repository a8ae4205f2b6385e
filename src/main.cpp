// The `tenon` command (shared/spec/cli.md). Results go to standard output,
// diagnostics to standard error; nothing is printed on stdout unless the
// command succeeds in producing an answer.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "tenon/core/error.hpp"

namespace {

constexpr int kExitBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tenon: a task-level robot planner for assembly operations", "tenon"};
  app.set_version_flag("--version", std::string("tenon ") + TENON_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  tenon::cli::Options options;

  CLI::App* validate = app.add_subcommand("validate", "Load and check a workspace file; print its object database");
  validate->add_option("FILE", options.file, "workspace file (YAML or JSON)")->required();
  validate->add_flag("--json", options.json, "print one JSON document");

  CLI::App* plan = app.add_subcommand("plan", "Plan the tasks of a workspace file");
  plan->add_option("FILE", options.file, "workspace file (YAML or JSON)")->required();
  plan->add_flag("--json", options.json, "print one JSON document");
  plan->add_flag("--trace", options.trace, "print the planner's reasoning step by step");
  plan->add_option("--answers", options.answers,
                   "how questions the rules cannot decide are answered: yes, no or ask (prompt)")
      ->check(CLI::IsMember({"yes", "no", "ask"}));
  plan->add_option("--search", options.search,
                   "search strategy: fast (conflict-directed, default) or chronological (the paper's)")
      ->check(CLI::IsMember({"fast", "chronological"}));
  plan->add_option("--geometry", options.geometry_flag,
                   "check accessibility on the solid model of the subassembly: on (default) or off")
      ->check(CLI::IsMember({"on", "off"}));
  plan->add_flag("--commands", options.commands, "print each step's robot commands (docs/commands.md)");
  plan->add_option("--max-steps", options.max_steps,
                   "give up (exit 3) after this many search steps")
      ->check(CLI::PositiveNumber);

  CLI::App* solve = app.add_subcommand("solve", "Find poses that satisfy the file's spatial relations");
  solve->add_option("FILE", options.file, "workspace file (YAML or JSON)")->required();
  solve->add_flag("--json", options.json, "print one JSON document");

  CLI::App* access = app.add_subcommand("access", "Say whether a feature is accessible after N steps of the plan");
  access->add_option("FILE", options.file, "workspace file (YAML or JSON)")->required();
  access->add_option("--after", options.after, "number of plan steps executed first")->required()
      ->check(CLI::NonNegativeNumber);
  access->add_option("--feature", options.feature, "OBJECT.FEATURE")->required();
  access->add_flag("--json", options.json, "print one JSON document");
  access->add_option("--answers", options.answers, "answers to the planner's questions: yes, no or ask")
      ->check(CLI::IsMember({"yes", "no", "ask"}));
  access->add_option("--search", options.search, "search strategy: fast or chronological")
      ->check(CLI::IsMember({"fast", "chronological"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n" << "run `tenon --help` for usage\n";
    return kExitBadInput;
  }

  options.geometry = options.geometry_flag != "off";
  try {
    if (validate->parsed()) return tenon::cli::Validate(options);
    if (plan->parsed()) return tenon::cli::Plan(options);
    if (solve->parsed()) return tenon::cli::Solve(options);
    if (access->parsed()) return tenon::cli::Access(options);
  } catch (const tenon::InvalidInput& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    // Not a user error: report it rather than crash.
    std::cerr << "error: internal: " << e.what() << "\n";
    return 4;
  }
  return kExitBadInput;
}
