#pragma once
// The search's reasoning as data (private to the planner). The search and
// the pipeline around it emit these events; the presenter (presenter.hpp)
// turns them into the prose of the paper's Appendix D. Neither knows the
// other's job: the search never builds a sentence, the presenter never
// decides anything.

#include <string>

#include "tenon/planner/questions.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::planner {

/// One step of the search. Nodes are indices into GoalNetwork::nodes,
/// tasks 0-based indices into Workspace::tasks.
struct SearchEvent {
  enum class Kind {
    kSearchBegins,        ///< the search starts on one execution order; `other`: nogoods it avoids
    kCurrentChoice,       ///< `node` is its goal's current choice before propagation
    kPropagated,          ///< ACCESSIBLE `feature`, a precondition of `other`, joins the postconditions of `node`'s goal
    kCheckPostconditions, ///< `node` is checked against the postconditions of its goal
    kOccupied,            ///< `feature` is occupied by `node` (`consumed`: eliminated)
    kInaccessible,        ///< `feature` will not be accessible after `node`
    kUnanswered,          ///< nobody can say whether `feature` is accessible after `node`
    kQuestionAnswered,    ///< `text` asked about `node` and `feature`; `accessible`, `by`
    kQuestionUnanswered,  ///< `text` asked; nobody answered
    kCandidateTried,      ///< `node` tried for its goal (task `task`)
    kCandidateConflict,   ///< `node` clashes over `feature` with the choice `other`
    kNogoodCompleted,     ///< `node` would complete a recorded nogood; `text` its reason
    kCandidateAccepted,   ///< `node` holds against the goals already chosen
    kAlternativeChosen,   ///< `node` is accepted after earlier candidates of its goal gave way
    kBacktrack,           ///< `node` is abandoned after being chosen
    kGoalExhausted,       ///< no candidate of task `task` holds under the choices above it
    kPlanRejected,        ///< the validator rejects the tentative plan; `text` its reason
    kPlanChosen,          ///< the search found a complete plan
    kNewChoice,           ///< after a rejected plan, task `task` takes `node` instead of `other`
  };
  Kind kind = Kind::kSearchBegins;
  int task = -1;
  int node = -1;
  int other = -1;
  FeatureId feature;
  bool consumed = false;
  bool accessible = false;
  bool by_geometry = false;  ///< kAlternativeChosen: what gave way was a combination the validator rejected
  AnswerSource by = AnswerSource::kDefault;
  std::string text;
};

/// Where events go. `enabled()` false: nobody listens, and the search
/// skips building them.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual bool enabled() const = 0;
  virtual void Emit(const SearchEvent& event) = 0;
};

}  // namespace tenon::planner
