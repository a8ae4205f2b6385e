#pragma once
// `tenon execute` (docs/cli.md): its own flags beside the common ones.

#include <string>

#include "commands.hpp"

namespace tenon::cli {

struct ExecuteArgs {
  std::string faults;        ///< --faults FILE
  double fault_rate = 0;     ///< --fault-rate R
  bool rate_given = false;   ///< whether --fault-rate was given
  long long seed = 1;        ///< --seed S
  int trials = 0;            ///< --trials N; 0: one run
};

int Execute(const Options& options, const ExecuteArgs& args);

}  // namespace tenon::cli
