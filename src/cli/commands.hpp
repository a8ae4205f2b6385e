#pragma once
// The subcommands of `tenon`, each returning its exit status
// (shared/spec/cli.md): 0 answered, 1 proved impossible, 2 bad input,
// 3 undecided. Bad input is raised as tenon::InvalidInput.

#include <string>

namespace tenon::cli {

struct Options {
  std::string file;
  bool json = false;
  bool trace = false;
  std::string answers;  ///< "", "yes", "no" or "ask"
  std::string search = "fast";
  long max_steps = 0;   ///< 0: the planner's default budget
  int after = 0;
  std::string feature;
};

int Validate(const Options& options);
int Plan(const Options& options);
int Solve(const Options& options);
int Access(const Options& options);

}  // namespace tenon::cli
