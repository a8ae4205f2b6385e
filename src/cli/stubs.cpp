// Subcommands whose machinery is not in this build yet: they answer
// "undecided" (exit 3) and say so, rather than pretend.

#include <iostream>

#include "commands.hpp"
#include "tenon/loader.hpp"

namespace tenon::cli {

int Solve(const Options& options) {
  LoadWorkspace(options.file);
  std::cerr << "undecided: `tenon solve` is not available in this build yet\n";
  return 3;
}

int Access(const Options& options) {
  LoadWorkspace(options.file);
  std::cerr << "undecided: `tenon access` needs the geometric model of the subassembly, "
               "which is not in this build yet\n";
  return 3;
}

}  // namespace tenon::cli
