#pragma once
// Questions that the rules cannot decide (section 4.6: "will A4 be accessible
// after this operation?") go through one interface, answered by geometry, by
// the user, or by a default.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tenon/planner/goal_network.hpp"

namespace tenon::planner {

/// Will `feature` still be accessible after the operation of `task`, done
/// with the mating features `mating`?
struct Question {
  int task = -1;                ///< 0-based task whose operation is in question
  std::vector<MatingPair> mating;
  FeatureId feature;
  std::string text;             ///< readable, in the paper's words
};

enum class AnswerSource { kGeometry, kUser, kDefault };
std::string ToString(AnswerSource source);

struct Answer {
  bool accessible = false;
  AnswerSource by = AnswerSource::kDefault;
  std::vector<std::string> blocked_by;  ///< geometry: the objects in the way
};

/// Something that can answer questions. Returning nothing means "cannot say".
class Answerer {
 public:
  virtual ~Answerer() = default;
  virtual std::optional<Answer> Ask(const Question& question) = 0;
};

/// Answers every question the same way (`--answers yes|no`).
class FixedAnswerer : public Answerer {
 public:
  explicit FixedAnswerer(bool accessible) : accessible_(accessible) {}
  std::optional<Answer> Ask(const Question&) override {
    return Answer{accessible_, AnswerSource::kDefault, {}};
  }

 private:
  bool accessible_;
};

/// Asks a person through a callback (`--answers ask`); the callback returns
/// nothing when no answer could be had.
class UserAnswerer : public Answerer {
 public:
  explicit UserAnswerer(std::function<std::optional<bool>(const Question&)> ask) : ask_(std::move(ask)) {}
  std::optional<Answer> Ask(const Question& question) override {
    auto yes = ask_(question);
    if (!yes) return std::nullopt;
    return Answer{*yes, AnswerSource::kUser, {}};
  }

 private:
  std::function<std::optional<bool>(const Question&)> ask_;
};

/// Tries each answerer in turn (geometry first, then the user or a default).
class ChainAnswerer : public Answerer {
 public:
  void Add(Answerer* answerer) { chain_.push_back(answerer); }
  std::optional<Answer> Ask(const Question& question) override {
    for (Answerer* a : chain_)
      if (auto answer = a->Ask(question)) return answer;
    return std::nullopt;
  }

 private:
  std::vector<Answerer*> chain_;
};

}  // namespace tenon::planner
