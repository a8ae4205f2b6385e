#include "tenon/solver/summary.hpp"

namespace tenon::solver {

const char* SolveStatusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kInconsistent:
      return "inconsistent";
    case SolveStatus::kUndecided:
      return "undecided";
  }
  return "?";
}

}  // namespace tenon::solver
