// The search over choice points. Goals are assigned from the last in the
// execution order to the first, as the paper's propagation runs: a later
// goal's choice stands, and its accessibility preconditions become
// postconditions of the earlier goals, which pick alternatives that respect
// them (section 4.6).
//
// The conflict-directed strategy adds, after each choice, the effects of the
// choice carried to the goals not yet chosen (forward checking of occupied
// features: the propagation in both directions that section 6 asks for),
// a matching test between the remaining goals and the features they may use
// (a goal cannot share a feature with another), a record of every
// conflicting pair of choices (never computed, nor asked, twice), and
// backjumping to the most recent goal that caused a conflict (Prosser's
// FC-CBJ). The chronological strategy is the paper's: try the next
// alternative of the goal just before.

#include "search.hpp"

#include "events.hpp"
#include "presenter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace tenon::planner {

void SortByPreference(const GoalNetwork& network, std::vector<int>& nodes) {
  std::stable_sort(nodes.begin(), nodes.end(), [&](int a, int b) {
    const GoalNode& x = network.nodes[static_cast<std::size_t>(a)];
    const GoalNode& y = network.nodes[static_cast<std::size_t>(b)];
    if (std::abs(x.confidence - y.confidence) > kSameConfidence) return x.confidence > y.confidence;
    return x.enumeration_index > y.enumeration_index;
  });
}

namespace {

struct BudgetExhausted {};

enum class Clash { kNone, kShared, kInaccessible, kUnanswered };

struct PairCheck {
  Clash clash = Clash::kNone;
  FeatureId feature;
};

class Search {
 public:
  Search(const Workspace& ws, const Database& db, const GoalNetwork& net, const std::vector<int>& order,
         const PlanOptions& options, EventSink& events, QuestionCache& cache, const std::vector<Nogood>& nogoods,
         bool first_round)
      : ws_(ws), db_(db), net_(net), options_(options), events_(events), cache_(cache),
        fast_(options.search == SearchStrategy::kConflictDirected), first_round_(first_round), nogoods_(nogoods) {
    for (std::size_t g = 0; g < nogoods.size(); ++g)
      for (auto [t, node] : nogoods[g].choices) by_node_.emplace_back(node, static_cast<int>(g));
    std::stable_sort(by_node_.begin(), by_node_.end(), [](auto a, auto b) { return a.first < b.first; });
    n_ = static_cast<int>(order.size());
    order_ = order;
    position_.assign(static_cast<std::size_t>(n_), 0);
    for (int i = 0; i < n_; ++i) position_[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
    // Depth d chooses for the d-th goal from the end of the execution order.
    for (int i = n_ - 1; i >= 0; --i) var_.push_back(order[static_cast<std::size_t>(i)]);
    for (int t = 0; t < n_; ++t) {
      std::vector<int> domain = net.Candidates(t);
      SortByPreference(net, domain);
      domain_.push_back(domain);
    }
    pruned_.assign(net.nodes.size(), -1);
    prune_log_.assign(static_cast<std::size_t>(n_), {});
    choice_.assign(static_cast<std::size_t>(n_), -1);
    int next = 0;
    for (std::size_t o = 0; o < ws.objects.size(); ++o) {
      global_.emplace_back();
      for (std::size_t f = 0; f < ws.objects[o].features.size(); ++f) global_.back().push_back(next++);
    }
    feature_count_ = next;
    // users_ in CSR form: count, then place (in task and domain order).
    users_begin_.assign(static_cast<std::size_t>(feature_count_) + 1, 0);
    for (int t = 0; t < n_; ++t)
      for (int c : domain_[static_cast<std::size_t>(t)])
        for (FeatureId f : Features(c)) ++users_begin_[static_cast<std::size_t>(Global(f)) + 1];
    for (std::size_t f = 0; f < static_cast<std::size_t>(feature_count_); ++f) users_begin_[f + 1] += users_begin_[f];
    users_.resize(static_cast<std::size_t>(users_begin_.back()));
    {
      std::vector<int> place(users_begin_.begin(), users_begin_.end() - 1);
      for (int t = 0; t < n_; ++t)
        for (int c : domain_[static_cast<std::size_t>(t)])
          for (FeatureId f : Features(c)) users_[static_cast<std::size_t>(place[static_cast<std::size_t>(Global(f))]++)] = c;
    }
    alive_.assign(static_cast<std::size_t>(n_), 0);
    for (int t = 0; t < n_; ++t) alive_[static_cast<std::size_t>(t)] = static_cast<int>(domain_[static_cast<std::size_t>(t)].size());
    depth_of_.assign(static_cast<std::size_t>(n_), 0);
    for (int d = 0; d < n_; ++d) depth_of_[static_cast<std::size_t>(var_[static_cast<std::size_t>(d)])] = d;
    mark_.assign(static_cast<std::size_t>(feature_count_), -1);
    // Operands by object, compared as names are (two objects of one name
    // are the same operand): each object's name stands for the first
    // object of that name.
    std::unordered_map<std::string_view, int> first_of_name;
    canonical_.reserve(ws.objects.size());
    for (std::size_t o = 0; o < ws.objects.size(); ++o)
      canonical_.push_back(first_of_name.emplace(ws.objects[o].name, static_cast<int>(o)).first->second);
    auto canonical = [&](const std::string& name) {
      auto it = first_of_name.find(name);
      return it == first_of_name.end() ? -1 : it->second;
    };
    operands_.reserve(ws.tasks.size());
    for (const Task& task : ws.tasks) operands_.push_back({canonical(task.first), canonical(task.second)});
    BuildSlots();
    BuildTouching();
    frame_at_depth_.assign(static_cast<std::size_t>(n_), -1);
  }

  SearchOutcome Run();

 private:
  const GoalNode& Node(int i) const { return net_.nodes[static_cast<std::size_t>(i)]; }
  /// A node's mating features: each pair's first, then its second.
  class FeatureView {
   public:
    class Iterator {
     public:
      Iterator(const MatingPair* pairs, std::size_t k) : pairs_(pairs), k_(k) {}
      FeatureId operator*() const { return k_ % 2 == 0 ? pairs_[k_ / 2].first : pairs_[k_ / 2].second; }
      Iterator& operator++() {
        ++k_;
        return *this;
      }
      bool operator!=(const Iterator& other) const { return k_ != other.k_; }

     private:
      const MatingPair* pairs_;
      std::size_t k_;
    };
    explicit FeatureView(const SmallList<MatingPair, 2>& mating) : pairs_(mating.data()), size_(2 * mating.size()) {}
    std::size_t size() const { return size_; }
    FeatureId operator[](std::size_t k) const { return *Iterator(pairs_, k); }
    Iterator begin() const { return {pairs_, 0}; }
    Iterator end() const { return {pairs_, size_}; }

   private:
    const MatingPair* pairs_;
    std::size_t size_;
  };
  FeatureView Features(int node) const { return FeatureView(Node(node).mating); }
  /// The recorded nogoods that node belongs to, as (node, nogood).
  std::span<const std::pair<int, int>> NogoodsOf(int node) const {
    const auto by = [](const std::pair<int, int>& a, const std::pair<int, int>& b) { return a.first < b.first; };
    const auto [begin, end] = std::equal_range(by_node_.begin(), by_node_.end(), std::pair<int, int>(node, 0), by);
    return {begin, end};
  }
  /// The candidates that use global feature f.
  std::span<const int> Users(int f) const {
    const auto i = static_cast<std::size_t>(f);
    return {users_.data() + users_begin_[i], static_cast<std::size_t>(users_begin_[i + 1] - users_begin_[i])};
  }
  int Global(FeatureId f) const { return global_[static_cast<std::size_t>(f.object)][static_cast<std::size_t>(f.feature)]; }
  bool Operand(int t, int object) const {
    const int c = canonical_[static_cast<std::size_t>(object)];
    const auto& [first, second] = operands_[static_cast<std::size_t>(t)];
    return c == first || c == second;
  }
  static std::uint64_t PairKey(int earlier, int later) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(earlier)) << 32) | static_cast<std::uint32_t>(later);
  }

  std::optional<FeatureId> Shared(int a, int b) const;
  /// Whether the pair's check can find nothing: no shared feature, and no
  /// feature of the later goal on an operand of the earlier (so nothing
  /// propagates and nothing is asked).
  bool Independent(int earlier, int later) const;
  /// The index of goals by the objects they work on (see `touching_`).
  void BuildTouching();
  /// Calls `visit(d2)` on each depth d2 < d, in increasing order, whose goal
  /// shares an operand with task t (all depths below d without the index),
  /// until `visit` returns false.
  template <typename Visit>
  void ForEachTouchingDepth(int t, int d, Visit visit) const;
  /// The same over tasks, in increasing task order.
  template <typename Visit>
  void ForEachTouchingTask(int t, Visit visit) const;
  /// How many distinct pairs of choices were checked.
  std::size_t PairsChecked();
  PairCheck Check(int a, int b);
  /// Section 4.6: ACCESSIBLE f, a precondition of a later goal, goes to the
  /// postconditions of the earlier goal whose choice is `earlier` when that
  /// goal has f's object as an operand and its choice uses f or a feature
  /// related to f.
  bool Propagates(int earlier, FeatureId f) const;
  /// Reports the propagation of the later goal's preconditions to the
  /// earlier goal; returns whether any were propagated.
  bool EmitPropagation(int earlier, int later);
  /// Reports why the earlier goal's choice violates a postcondition.
  void EmitVerdict(int earlier, const PairCheck& check);
  void Emit(SearchEvent::Kind kind, int node, int task = -1) {
    SearchEvent e;
    e.kind = kind;
    e.node = node;
    e.task = task;
    events_.Emit(e);
  }
  bool Assign(int d, std::set<int>& conflict);
  bool ForwardCheck(int d, int node, std::set<int>& conflict);
  void Undo(int d);
  /// Whether the goals from `from_depth` on can still have distinct
  /// features (a matching of their slots); when not, the goals and the
  /// features of a set that needs more features than it has (Hall's
  /// condition), from MatchingFromScratch.
  bool Matching(int from_depth, std::vector<int>* hall_tasks, std::vector<int>* hall_features);
  /// The same question answered from nothing, the reference: used when the
  /// kept matching cannot be repaired, for the set that proves it.
  bool MatchingFromScratch(int from_depth, std::vector<int>* hall_tasks, std::vector<int>* hall_features) const;
  /// The slots of every goal and their options, once (see Matching).
  void BuildSlots();
  /// Candidate `c` leaves its goal's live set, or comes back.
  void SetLive(int c, bool live);
  /// Kuhn's augmenting path from slot `s`, over live options.
  bool Augment(int s);
  std::string FailureExplanation();
  std::vector<std::vector<Condition>> Postconditions() const;

  const Workspace& ws_;
  const Database& db_;
  const GoalNetwork& net_;
  const PlanOptions& options_;
  EventSink& events_;
  QuestionCache& cache_;
  bool fast_;
  int n_ = 0;
  std::vector<int> order_, position_, var_;
  std::vector<std::vector<int>> domain_;
  std::vector<int> pruned_;  ///< per node: the depth that pruned it, or -1
  std::vector<int> alive_;   ///< per task: candidates not pruned
  std::vector<int> depth_of_;  ///< per task: its depth in the search
  /// Per global feature f: the candidates that use it,
  /// users_[users_begin_[f] .. users_begin_[f + 1]).
  std::vector<int> users_, users_begin_;
  std::vector<int> mark_;    ///< scratch for Matching
  std::vector<std::vector<int>> prune_log_;
  std::vector<int> choice_;
  std::vector<std::vector<int>> global_;
  int feature_count_ = 0;
  /// Every pair of choices checked that could find something, by
  /// PairKey(earlier, later); the independent ones are found again at no
  /// cost and are not kept.
  std::unordered_map<std::uint64_t, PairCheck> record_;
  // Which pairs were checked, for their count, without a record per pair:
  // a candidate at depth d is checked against the choices at depths 0 ..
  // checked - 1, the first `checked` frames of the path that leads to it.
  // frames_ holds every choice made, with the frame of the choice one depth
  // up (a tree of the search's paths); a candidate considered is one entry
  // of considered_; a candidate passed over is checked against one choice
  // (passed_over_).
  struct Frame {
    int parent;  ///< frame at the depth above, or -1
    int node;
  };
  struct Considered {
    int node;
    int frame;    ///< frame at depth checked - 1
    int checked;  ///< how many choices it was checked against
  };
  std::vector<Frame> frames_;
  std::vector<int> frame_at_depth_;
  std::vector<Considered> considered_;
  std::vector<std::pair<int, int>> passed_over_;  ///< (candidate, choice)
  // The index: the goals that work on each object, by depth and by task,
  // in CSR form (touching_begin_[o] .. touching_begin_[o + 1]). Used only
  // when every candidate's features lie on its own goal's operands (then
  // two goals with no operand in common cannot clash, propagate or ask).
  bool indexed_ = false;
  std::vector<int> touching_begin_, touching_depths_, touching_tasks_;
  std::vector<int> canonical_;  ///< per object: the first object of its name
  std::vector<std::pair<int, int>> operands_;  ///< per task: its operands' canonical objects
  // The kept matching (Matching): slot_begin_[t] .. slot_begin_[t + 1] are
  // task t's slots, one per feature position of its candidates; slot s's
  // options are the distinct features at its position,
  // option_feature_[option_begin_[s] .. option_begin_[s + 1]), with
  // option_live_ counting the live candidates that put that feature there;
  // node_option_[node_option_begin_[c] + k] is candidate c's option at
  // position k. match_[s] is the option serving slot s (or -1), owner_[f]
  // the slot that feature f serves (or -1).
  std::vector<int> slot_begin_, slot_task_, option_begin_, option_feature_, option_live_;
  std::vector<int> node_option_begin_, node_option_;
  std::vector<int> match_, owner_, visited_;
  int visit_stamp_ = 0;
  SearchOutcome out_;
  std::string unanswered_;
  bool first_round_ = true;  ///< the first search in this order
  const std::vector<Nogood>& nogoods_;
  /// (node, nogood) for every choice of every nogood, by node (nogoods in
  /// order within a node).
  std::vector<std::pair<int, int>> by_node_;
};

std::optional<FeatureId> Search::Shared(int a, int b) const {
  for (FeatureId x : Features(a))
    for (FeatureId y : Features(b))
      if (x == y) return x;
  return std::nullopt;
}

bool Search::Propagates(int earlier, FeatureId f) const {
  if (!Operand(Node(earlier).task, f.object)) return false;
  for (FeatureId g : Features(earlier))
    if (g == f || db_.AreRelated(f, g)) return true;
  return false;
}

bool Search::EmitPropagation(int earlier, int later) {
  bool any = false;
  for (FeatureId f : Features(later)) {
    if (!Propagates(earlier, f)) continue;
    any = true;
    SearchEvent e;
    e.kind = SearchEvent::Kind::kPropagated;
    e.node = earlier;
    e.other = later;
    e.feature = f;
    events_.Emit(e);
  }
  if (any) Emit(SearchEvent::Kind::kCheckPostconditions, earlier);
  return any;
}

void Search::EmitVerdict(int earlier, const PairCheck& check) {
  SearchEvent e;
  e.node = earlier;
  e.feature = check.feature;
  if (check.clash == Clash::kShared) {
    e.kind = SearchEvent::Kind::kOccupied;
    for (const MatingPair& p : Node(earlier).mating)
      if (p.first == check.feature || p.second == check.feature)
        e.consumed = Consumes(Node(earlier).operation, p, db_, ws_.tolerances);
  } else if (check.clash == Clash::kInaccessible) {
    e.kind = SearchEvent::Kind::kInaccessible;
  } else if (check.clash == Clash::kUnanswered) {
    e.kind = SearchEvent::Kind::kUnanswered;
  } else {
    return;
  }
  events_.Emit(e);
}

bool Search::Independent(int earlier, int later) const {
  const int te = Node(earlier).task;
  for (FeatureId f : Features(later))
    if (Operand(te, f.object)) return false;
  return !Shared(earlier, later);
}

std::size_t Search::PairsChecked() {
  // A pair's deeper candidate is the one considered (a task's depth is
  // fixed), so the pairs of different candidates differ; a candidate
  // considered once, and never passed over, met `checked` distinct choices
  // (one per depth). The others' choices are collected.
  std::vector<std::pair<int, int>> entries;  // (candidate, index in considered_ or -1 - passed_over_)
  entries.reserve(considered_.size() + passed_over_.size());
  for (std::size_t i = 0; i < considered_.size(); ++i) entries.emplace_back(considered_[i].node, static_cast<int>(i));
  for (std::size_t i = 0; i < passed_over_.size(); ++i) entries.emplace_back(passed_over_[i].first, -1 - static_cast<int>(i));
  std::sort(entries.begin(), entries.end());
  std::size_t count = 0;
  std::vector<int> met;
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i;
    while (j < entries.size() && entries[j].first == entries[i].first) ++j;
    if (j == i + 1 && entries[i].second >= 0) {
      count += static_cast<std::size_t>(considered_[static_cast<std::size_t>(entries[i].second)].checked);
    } else {
      met.clear();
      for (std::size_t k = i; k < j; ++k) {
        const int e = entries[k].second;
        if (e < 0) {
          met.push_back(passed_over_[static_cast<std::size_t>(-1 - e)].second);
          continue;
        }
        const Considered& c = considered_[static_cast<std::size_t>(e)];
        int frame = c.frame;
        for (int n = 0; n < c.checked; ++n, frame = frames_[static_cast<std::size_t>(frame)].parent)
          met.push_back(frames_[static_cast<std::size_t>(frame)].node);
      }
      std::sort(met.begin(), met.end());
      count += static_cast<std::size_t>(std::unique(met.begin(), met.end()) - met.begin());
    }
    i = j;
  }
  return count;
}

void Search::BuildTouching() {
  indexed_ = true;
  for (const auto& [first, second] : operands_) indexed_ &= first >= 0 && second >= 0;
  for (int t = 0; t < n_ && indexed_; ++t)
    for (int c : domain_[static_cast<std::size_t>(t)])
      for (FeatureId f : Features(c)) indexed_ &= Operand(t, f.object);
  if (!indexed_) return;
  const std::size_t objects = canonical_.size();
  touching_begin_.assign(objects + 1, 0);
  auto each_operand = [&](int t, auto visit) {
    const auto& [first, second] = operands_[static_cast<std::size_t>(t)];
    visit(first);
    if (second != first) visit(second);
  };
  for (int t = 0; t < n_; ++t) each_operand(t, [&](int o) { ++touching_begin_[static_cast<std::size_t>(o) + 1]; });
  for (std::size_t o = 0; o < objects; ++o) touching_begin_[o + 1] += touching_begin_[o];
  touching_depths_.resize(static_cast<std::size_t>(touching_begin_[objects]));
  touching_tasks_.resize(touching_depths_.size());
  std::vector<int> fill(touching_begin_.begin(), touching_begin_.end() - 1);
  for (int t = 0; t < n_; ++t)  // in task order
    each_operand(t, [&](int o) { touching_tasks_[static_cast<std::size_t>(fill[static_cast<std::size_t>(o)]++)] = t; });
  for (std::size_t o = 0; o < objects; ++o) {
    const auto b = touching_begin_[o], e = touching_begin_[o + 1];
    for (int i = b; i < e; ++i)
      touching_depths_[static_cast<std::size_t>(i)] = depth_of_[static_cast<std::size_t>(touching_tasks_[static_cast<std::size_t>(i)])];
    std::sort(touching_depths_.begin() + b, touching_depths_.begin() + e);
  }
}

namespace {

/// Calls `visit` on the union of two ascending ranges, ascending, values
/// below `limit`, until it returns false.
template <typename Visit>
void MergeAscending(const int* a, const int* a_end, const int* b, const int* b_end, int limit, Visit visit) {
  int last = -1;
  while (true) {
    const bool take_a = a != a_end && (b == b_end || *a <= *b);
    if (!take_a && b == b_end) return;
    const int v = take_a ? *a++ : *b++;
    if (v >= limit) return;
    if (v == last) continue;
    last = v;
    if (!visit(v)) return;
  }
}

}  // namespace

template <typename Visit>
void Search::ForEachTouchingDepth(int t, int d, Visit visit) const {
  if (!indexed_) {
    for (int d2 = 0; d2 < d; ++d2)
      if (!visit(d2)) return;
    return;
  }
  const auto& [first, second] = operands_[static_cast<std::size_t>(t)];
  const int* base = touching_depths_.data();
  const auto f = static_cast<std::size_t>(first), s = static_cast<std::size_t>(second);
  const bool two = second != first;
  MergeAscending(base + touching_begin_[f], base + touching_begin_[f + 1], two ? base + touching_begin_[s] : nullptr,
                 two ? base + touching_begin_[s + 1] : nullptr, d, visit);
}

template <typename Visit>
void Search::ForEachTouchingTask(int t, Visit visit) const {
  if (!indexed_) {
    for (int l = 0; l < n_; ++l)
      if (!visit(l)) return;
    return;
  }
  const auto& [first, second] = operands_[static_cast<std::size_t>(t)];
  const int* base = touching_tasks_.data();
  const auto f = static_cast<std::size_t>(first), s = static_cast<std::size_t>(second);
  const bool two = second != first;
  MergeAscending(base + touching_begin_[f], base + touching_begin_[f + 1], two ? base + touching_begin_[s] : nullptr,
                 two ? base + touching_begin_[s + 1] : nullptr, n_, visit);
}

PairCheck Search::Check(int a, int b) {
  const int ta = Node(a).task, tb = Node(b).task;
  const int earlier = position_[static_cast<std::size_t>(ta)] < position_[static_cast<std::size_t>(tb)] ? a : b;
  const int later = earlier == a ? b : a;
  const std::uint64_t key = PairKey(earlier, later);
  if (Independent(earlier, later)) return {};  // nothing to find, propagate or ask
  if (auto it = record_.find(key); it != record_.end()) return it->second;
  PairCheck check;
  const bool traced = events_.enabled() && EmitPropagation(earlier, later);
  // A feature occupied by the earlier goal is gone for the later one.
  if (auto shared = Shared(earlier, later)) {
    check = {Clash::kShared, *shared};
  } else {
    // ACCESSIBLE f, a precondition of the later goal, propagated to the
    // earlier goal when that goal works on f's object next to f: the rules
    // cannot decide; the answer comes from geometry, the user or a default.
    const int te = Node(earlier).task;
    for (FeatureId f : Features(later)) {
      if (!Operand(te, f.object)) continue;
      bool related = false;
      for (FeatureId g : Features(earlier)) related |= db_.AreRelated(f, g);
      if (!related) continue;
      const auto qkey = std::make_pair(earlier, f);
      if (!cache_.answers.count(qkey)) {
        Question q;
        q.task = te;
        q.mating = Node(earlier).mating;
        q.feature = f;
        q.text = "The goal is to execute the operation " + Describe(Node(earlier), db_) + ". Will the feature " +
                 db_.Name(f) + " be accessible after execution of this operation?";
        std::optional<Answer> answer = options_.answerer ? options_.answerer->Ask(q) : std::nullopt;
        cache_.answers[qkey] = answer;
        if (answer) out_.questions.push_back({q.text, answer->accessible, answer->by});
        else if (unanswered_.empty()) unanswered_ = q.text;
        if (events_.enabled()) {
          SearchEvent e;
          e.kind = answer ? SearchEvent::Kind::kQuestionAnswered : SearchEvent::Kind::kQuestionUnanswered;
          e.task = te;
          e.node = earlier;
          e.feature = f;
          e.text = q.text;
          if (answer) e.accessible = answer->accessible, e.by = answer->by;
          events_.Emit(e);
        }
      }
      const std::optional<Answer>& answer = cache_.answers[qkey];
      if (!answer) {
        check = {Clash::kUnanswered, f};
        break;
      }
      if (!answer->accessible) {
        check = {Clash::kInaccessible, f};
        break;
      }
    }
  }
  if (check.clash != Clash::kNone) {
    ++out_.stats.conflicts;
    if (check.clash != Clash::kShared) out_.order_dependent = true;
  }
  if (traced) EmitVerdict(earlier, check);
  record_.emplace(key, check);
  return check;
}

bool Search::ForwardCheck(int d, int node, std::set<int>& conflict) {
  // The effects of the choice carried forward: every candidate of a goal not
  // yet chosen that uses one of its features is out.
  int wiped = -1;
  for (FeatureId f : Features(node))
    for (int c : Users(Global(f))) {
      const int t2 = Node(c).task;
      if (depth_of_[static_cast<std::size_t>(t2)] <= d || pruned_[static_cast<std::size_t>(c)] >= 0) continue;
      pruned_[static_cast<std::size_t>(c)] = d;
      SetLive(c, false);
      prune_log_[static_cast<std::size_t>(d)].push_back(c);
      if (--alive_[static_cast<std::size_t>(t2)] == 0 && wiped < 0) wiped = t2;
    }
  if (wiped >= 0) {
    for (int c : domain_[static_cast<std::size_t>(wiped)]) conflict.insert(pruned_[static_cast<std::size_t>(c)]);
    return false;
  }
  // Nothing pruned: the remaining goals are a part of a problem whose
  // matching existed, so it still does.
  if (prune_log_[static_cast<std::size_t>(d)].empty()) return true;
  std::vector<int> hall;
  if (!Matching(d + 1, &hall, nullptr)) {
    for (int t : hall)
      for (int c : domain_[static_cast<std::size_t>(t)])
        if (pruned_[static_cast<std::size_t>(c)] >= 0) conflict.insert(pruned_[static_cast<std::size_t>(c)]);
    conflict.insert(d);
    return false;
  }
  return true;
}

void Search::Undo(int d) {
  for (int c : prune_log_[static_cast<std::size_t>(d)]) {
    pruned_[static_cast<std::size_t>(c)] = -1;
    SetLive(c, true);
    ++alive_[static_cast<std::size_t>(Node(c).task)];
  }
  prune_log_[static_cast<std::size_t>(d)].clear();
}

void Search::BuildSlots() {
  node_option_begin_.assign(net_.nodes.size(), -1);
  slot_begin_.reserve(static_cast<std::size_t>(n_) + 1);
  std::vector<int> option_of(static_cast<std::size_t>(feature_count_), -1);
  for (int t = 0; t < n_; ++t) {
    slot_begin_.push_back(static_cast<int>(option_begin_.size()));
    const std::vector<int>& domain = domain_[static_cast<std::size_t>(t)];
    const std::size_t width = domain.empty() ? 0 : Node(domain.front()).mating.size() * 2;
    for (int c : domain) {
      node_option_begin_[static_cast<std::size_t>(c)] = static_cast<int>(node_option_.size());
      node_option_.resize(node_option_.size() + width, -1);
    }
    for (std::size_t k = 0; k < width; ++k) {
      option_begin_.push_back(static_cast<int>(option_feature_.size()));
      slot_task_.push_back(t);
      const int first = static_cast<int>(option_feature_.size());
      for (int c : domain) {
        const int f = Global(Features(c)[k]);
        int& o = option_of[static_cast<std::size_t>(f)];
        if (o < first) {  // not yet an option of this slot
          o = static_cast<int>(option_feature_.size());
          option_feature_.push_back(f);
          option_live_.push_back(0);
        }
        ++option_live_[static_cast<std::size_t>(o)];
        node_option_[static_cast<std::size_t>(node_option_begin_[static_cast<std::size_t>(c)]) + k] = o;
      }
    }
  }
  slot_begin_.push_back(static_cast<int>(option_begin_.size()));
  option_begin_.push_back(static_cast<int>(option_feature_.size()));
  match_.assign(slot_task_.size(), -1);
  owner_.assign(static_cast<std::size_t>(feature_count_), -1);
  visited_.assign(static_cast<std::size_t>(feature_count_), 0);
}

void Search::SetLive(int c, bool live) {
  const int t = Node(c).task;
  const int width = slot_begin_[static_cast<std::size_t>(t) + 1] - slot_begin_[static_cast<std::size_t>(t)];
  const int* options = node_option_.data() + node_option_begin_[static_cast<std::size_t>(c)];
  for (int k = 0; k < width; ++k) option_live_[static_cast<std::size_t>(options[k])] += live ? 1 : -1;
}

bool Search::Augment(int s) {
  const auto su = static_cast<std::size_t>(s);
  for (int o = option_begin_[su]; o < option_begin_[su + 1]; ++o) {
    if (option_live_[static_cast<std::size_t>(o)] == 0) continue;
    const int f = option_feature_[static_cast<std::size_t>(o)];
    if (visited_[static_cast<std::size_t>(f)] == visit_stamp_) continue;
    visited_[static_cast<std::size_t>(f)] = visit_stamp_;
    const int holder = owner_[static_cast<std::size_t>(f)];
    if (holder < 0 || Augment(holder)) {
      match_[su] = o;
      owner_[static_cast<std::size_t>(f)] = s;
      return true;
    }
  }
  return false;
}

bool Search::Matching(int from_depth, std::vector<int>* hall_tasks, std::vector<int>* hall_features) {
  // The matching of the last call is kept: a slot whose goal is now chosen
  // lets its feature go, a slot whose feature no live candidate offers any
  // longer is served anew by an augmenting path, and the others stand. Any
  // matching answers whether one exists; when none does, the set that
  // proves it comes from the reference (MatchingFromScratch), so that the
  // explanation is the same whatever the kept matching was.
  auto release = [&](std::size_t s) {
    owner_[static_cast<std::size_t>(option_feature_[static_cast<std::size_t>(match_[s])])] = -1;
    match_[s] = -1;
  };
  for (std::size_t s = 0; s < match_.size(); ++s) {
    if (match_[s] < 0) continue;
    if (depth_of_[static_cast<std::size_t>(slot_task_[s])] < from_depth ||
        option_live_[static_cast<std::size_t>(match_[s])] == 0)
      release(s);
  }
  for (int d = from_depth; d < n_; ++d) {
    const auto t = static_cast<std::size_t>(var_[static_cast<std::size_t>(d)]);
    for (int s = slot_begin_[t]; s < slot_begin_[t + 1]; ++s) {
      if (match_[static_cast<std::size_t>(s)] >= 0) continue;
      ++visit_stamp_;
      if (!Augment(s)) return MatchingFromScratch(from_depth, hall_tasks, hall_features);
    }
  }
  return true;
}

bool Search::MatchingFromScratch(int from_depth, std::vector<int>* hall_tasks, std::vector<int>* hall_features) const {
  // Slots: each feature position of each remaining goal. A slot may take any
  // feature that some live candidate puts there; no feature serves two
  // slots. A plan gives such a matching, so its absence proves there is none.
  struct Slot {
    int task;
    std::vector<int> options;
  };
  std::vector<Slot> slots;
  std::vector<int> users(static_cast<std::size_t>(feature_count_), 0);
  std::vector<int>& mark = const_cast<std::vector<int>&>(mark_);
  for (int d = from_depth; d < n_; ++d) {
    const int t = var_[static_cast<std::size_t>(d)];
    const std::size_t width = Node(domain_[static_cast<std::size_t>(t)].front()).mating.size() * 2;
    for (std::size_t k = 0; k < width; ++k) {
      Slot slot{t, {}};
      const int stamp = static_cast<int>(slots.size());
      for (int c : domain_[static_cast<std::size_t>(t)]) {
        if (pruned_[static_cast<std::size_t>(c)] >= 0) continue;
        const int f = Global(Features(c)[k]);
        if (mark[static_cast<std::size_t>(f)] == stamp) continue;
        mark[static_cast<std::size_t>(f)] = stamp;
        slot.options.push_back(f);
        ++users[static_cast<std::size_t>(f)];
      }
      slots.push_back(std::move(slot));
    }
  }
  std::fill(mark.begin(), mark.end(), -1);
  // A slot with a feature no other slot wants is always served: leave it out.
  std::vector<Slot> contested;
  for (Slot& s : slots) {
    const bool exclusive = std::any_of(s.options.begin(), s.options.end(),
                                       [&](int f) { return users[static_cast<std::size_t>(f)] == 1; });
    if (!exclusive) contested.push_back(std::move(s));
  }
  std::vector<int> owner(static_cast<std::size_t>(feature_count_), -1);
  std::vector<int> seen(static_cast<std::size_t>(feature_count_), -1);
  std::vector<int> slot_seen(contested.size(), -1);
  std::function<bool(int, int)> augment = [&](int s, int stamp) -> bool {
    slot_seen[static_cast<std::size_t>(s)] = stamp;
    for (int f : contested[static_cast<std::size_t>(s)].options) {
      if (seen[static_cast<std::size_t>(f)] == stamp) continue;
      seen[static_cast<std::size_t>(f)] = stamp;
      if (owner[static_cast<std::size_t>(f)] < 0 || augment(owner[static_cast<std::size_t>(f)], stamp)) {
        owner[static_cast<std::size_t>(f)] = s;
        return true;
      }
    }
    return false;
  };
  for (std::size_t s = 0; s < contested.size(); ++s) {
    if (augment(static_cast<int>(s), static_cast<int>(s))) continue;
    // The slots reached form a set that needs more features than it can have.
    std::set<int> tasks, feats;
    for (std::size_t k = 0; k < contested.size(); ++k)
      if (slot_seen[k] == static_cast<int>(s)) {
        tasks.insert(contested[k].task);
        for (int f : contested[k].options) feats.insert(f);
      }
    if (hall_tasks) hall_tasks->assign(tasks.begin(), tasks.end());
    if (hall_features) hall_features->assign(feats.begin(), feats.end());
    return false;
  }
  return true;
}

bool Search::Assign(int d, std::set<int>& conflict) {
  if (d == n_) return true;
  const int t = var_[static_cast<std::size_t>(d)];
  std::set<int> cs;
  int rejected = 0;
  bool by_geometry = false;  // a candidate gave way to a nogood
  const bool events = events_.enabled();
  auto conflict_event = [&](int node, int other, FeatureId f) {
    if (!events) return;
    SearchEvent e;
    e.kind = SearchEvent::Kind::kCandidateConflict;
    e.task = t;
    e.node = node;
    e.other = other;
    e.feature = f;
    events_.Emit(e);
  };
  for (int node : domain_[static_cast<std::size_t>(t)]) {
    Attempt attempt{t, Describe(Node(node), db_), false, {}};
    if (fast_ && pruned_[static_cast<std::size_t>(node)] >= 0) {
      // Already ruled out by a later goal's choice; the record says why.
      const int by = pruned_[static_cast<std::size_t>(node)];
      const int other = choice_[static_cast<std::size_t>(var_[static_cast<std::size_t>(by)])];
      const PairCheck check = Check(node, other);
      passed_over_.emplace_back(node, other);
      attempt.conflict = db_.Name(check.feature);
      out_.attempts.push_back(attempt);
      conflict_event(node, other, check.feature);
      ++rejected;
      ++out_.stats.retries;
      continue;
    }
    if (++out_.stats.steps > options_.max_steps) throw BudgetExhausted{};
    if (events) Emit(SearchEvent::Kind::kCandidateTried, node, t);
    int bad = -1;
    PairCheck why;
    // Against the choices above, nearest the root first; the goals that
    // share no operand with this one are skipped (nothing to find).
    ForEachTouchingDepth(t, d, [&](int d2) {
      const PairCheck check = Check(node, choice_[static_cast<std::size_t>(var_[static_cast<std::size_t>(d2)])]);
      if (check.clash != Clash::kNone) bad = d2, why = check;
      return bad < 0;
    });
    if (const int checked = bad >= 0 ? bad + 1 : d; checked > 0)
      considered_.push_back({node, frame_at_depth_[static_cast<std::size_t>(checked - 1)], checked});
    // A recorded nogood whose other choices are all made: this one completes it.
    bool completes_nogood = false;
    for (const auto& [member, g] : NogoodsOf(node)) {
      std::vector<int> depths;
      bool all = true;
      for (auto [t2, n2] : nogoods_[static_cast<std::size_t>(g)].choices) {
        if (t2 == t) continue;
        if (choice_[static_cast<std::size_t>(t2)] != n2) {
          all = false;
          break;
        }
        depths.push_back(depth_of_[static_cast<std::size_t>(t2)]);
      }
      if (!all) continue;
      completes_nogood = true;
      by_geometry = true;
      cs.insert(depths.begin(), depths.end());
      attempt.conflict = nogoods_[static_cast<std::size_t>(g)].reason;
      break;
    }
    if (completes_nogood) {
      out_.attempts.push_back(attempt);
      if (events) {
        SearchEvent e;
        e.kind = SearchEvent::Kind::kNogoodCompleted;
        e.task = t;
        e.node = node;
        e.text = attempt.conflict;
        events_.Emit(e);
      }
      ++rejected;
      ++out_.stats.retries;
      continue;
    }
    if (bad >= 0) {
      cs.insert(bad);
      attempt.conflict = db_.Name(why.feature);
      out_.attempts.push_back(attempt);
      conflict_event(node, choice_[static_cast<std::size_t>(var_[static_cast<std::size_t>(bad)])], why.feature);
      ++rejected;
      ++out_.stats.retries;
      continue;
    }
    attempt.accepted = true;
    out_.attempts.push_back(attempt);
    if (events) {
      Emit(SearchEvent::Kind::kCandidateAccepted, node, t);
      if (rejected > 0) {
        SearchEvent e;
        e.kind = SearchEvent::Kind::kAlternativeChosen;
        e.task = t;
        e.node = node;
        e.by_geometry = by_geometry;
        events_.Emit(e);
      }
    }
    choice_[static_cast<std::size_t>(t)] = node;
    frames_.push_back({d > 0 ? frame_at_depth_[static_cast<std::size_t>(d - 1)] : -1, node});
    frame_at_depth_[static_cast<std::size_t>(d)] = static_cast<int>(frames_.size()) - 1;
    if (fast_) {
      std::set<int> wipe;
      if (!ForwardCheck(d, node, wipe)) {
        Undo(d);
        ++out_.stats.backtracks;
        if (events) Emit(SearchEvent::Kind::kBacktrack, node, t);
        for (int x : wipe)
          if (x < d) cs.insert(x);
        ++rejected;
        continue;
      }
    }
    std::set<int> child;
    if (Assign(d + 1, child)) return true;
    ++out_.stats.backtracks;
    if (events) Emit(SearchEvent::Kind::kBacktrack, node, t);
    ++rejected;
    if (fast_) {
      Undo(d);
      if (!child.count(d)) {
        // This goal played no part in the failure below: jump over it.
        choice_[static_cast<std::size_t>(t)] = -1;
        conflict = child;
        return false;
      }
      for (int x : child)
        if (x < d) cs.insert(x);
    }
  }
  choice_[static_cast<std::size_t>(t)] = -1;
  if (events) Emit(SearchEvent::Kind::kGoalExhausted, -1, t);
  if (fast_)
    for (int node : domain_[static_cast<std::size_t>(t)])
      if (pruned_[static_cast<std::size_t>(node)] >= 0 && pruned_[static_cast<std::size_t>(node)] < d)
        cs.insert(pruned_[static_cast<std::size_t>(node)]);
  conflict = cs;
  return false;
}

std::string Search::FailureExplanation() {
  // The features fought over, and by which goals, from the conflict record.
  std::map<FeatureId, std::set<int>> contested;
  std::map<FeatureId, std::set<int>> inaccessible;
  // Sets of tasks: the record's order does not matter.
  for (const auto& [key, check] : record_) {
    if (check.clash == Clash::kNone) continue;
    auto& target = check.clash == Clash::kShared ? contested : inaccessible;
    target[check.feature].insert(Node(static_cast<int>(key >> 32)).task);
    target[check.feature].insert(Node(static_cast<int>(key & 0xffffffffu)).task);
  }
  auto goals = [&](const std::set<int>& ts) {
    std::string s;
    for (int t : ts) s += (s.empty() ? "" : ", ") + std::to_string(t + 1) + " (" + TaskText(ws_.tasks[static_cast<std::size_t>(t)]) + ")";
    return s;
  };
  // At most 6 contested features, 8 with the inaccessible ones and 10 with
  // the nogoods, whose reasons are said once each (one step's nogoods under
  // different feature choices often share it: a part no grasp can hold
  // fails with either hole).
  std::string text = "no combination of feature-level subgoals satisfies every goal";
  std::size_t shown = 0, left = 0;
  auto add = [&](std::size_t cap, const std::string& clause) {
    if (shown < cap) {
      text += "; " + clause;
      ++shown;
    } else {
      ++left;
    }
  };
  for (const auto& [f, ts] : contested) add(6, "goals " + goals(ts) + " each need " + db_.Name(f) + ", which only one of them can use");
  for (const auto& [f, ts] : inaccessible) add(8, db_.Name(f) + " would not be accessible for goals " + goals(ts));
  std::set<std::string> reasons;
  for (const Nogood& g : nogoods_)
    if (reasons.insert(g.reason).second) add(10, g.reason);
  if (left > 0) text += "; and more conflicts (" + std::to_string(PairsChecked()) + " pairs of choices recorded)";
  return text;
}

std::vector<std::vector<Condition>> Search::Postconditions() const {
  std::vector<std::vector<Condition>> post(static_cast<std::size_t>(n_));
  for (int e = 0; e < n_; ++e)
    ForEachTouchingTask(e, [&](int l) {  // the others propagate nothing to e
      if (position_[static_cast<std::size_t>(e)] >= position_[static_cast<std::size_t>(l)]) return true;
      const int ce = choice_[static_cast<std::size_t>(e)], cl = choice_[static_cast<std::size_t>(l)];
      for (FeatureId f : Features(cl))
        if (Propagates(ce, f)) post[static_cast<std::size_t>(e)].push_back({Condition::Kind::kAccessible, f, l});
      return true;
    });
  return post;
}

SearchOutcome Search::Run() {
  out_.order = order_;
  if (events_.enabled()) {
    SearchEvent begins;
    begins.kind = SearchEvent::Kind::kSearchBegins;
    begins.other = static_cast<int>(nogoods_.size());
    events_.Emit(begins);
    // The current choices are the same in every round: said once.
    if (first_round_)
      for (int t = 0; t < n_; ++t) Emit(SearchEvent::Kind::kCurrentChoice, domain_[static_cast<std::size_t>(t)].front(), t);
  }
  try {
    std::vector<int> hall_tasks, hall_features;
    if (fast_ && !Matching(0, &hall_tasks, &hall_features)) {
      std::string goals, feats;
      for (int t : hall_tasks)
        goals += (goals.empty() ? "" : ", ") + std::to_string(t + 1) + " (" + TaskText(ws_.tasks[static_cast<std::size_t>(t)]) + ")";
      for (int g : hall_features) {
        for (std::size_t o = 0; o < global_.size(); ++o)
          for (std::size_t f = 0; f < global_[o].size(); ++f)
            if (global_[o][f] == g) feats += (feats.empty() ? "" : ", ") + db_.Name({static_cast<int>(o), static_cast<int>(f)});
      }
      out_.status = PlanStatus::kInfeasible;
      out_.explanation = "goals " + goals + " need more distinct features than there are: together they can use only " +
                         std::to_string(hall_features.size()) + " features (" + feats +
                         "), and no feature can serve two goals";
      return out_;
    }
    std::set<int> conflict;
    if (Assign(0, conflict)) {
      if (events_.enabled()) Emit(SearchEvent::Kind::kPlanChosen, -1);
      out_.status = PlanStatus::kPlanned;
      out_.choice = choice_;
      out_.postconditions = Postconditions();
    } else if (!unanswered_.empty()) {
      out_.status = PlanStatus::kUndecided;
      out_.explanation = "a question could not be answered: " + unanswered_;
    } else {
      out_.status = PlanStatus::kInfeasible;
      out_.explanation = FailureExplanation();
    }
  } catch (const BudgetExhausted&) {
    out_.status = PlanStatus::kUndecided;
    out_.budget_exhausted = true;
    out_.explanation = "the search budget of " + std::to_string(options_.max_steps) +
                       " steps ran out before a plan was found or proved impossible";
  }
  return out_;
}

}  // namespace

SearchOutcome RunSearch(const Workspace& ws, const Database& db, const GoalNetwork& network,
                        const std::vector<int>& order, const PlanOptions& options, EventSink& events,
                        QuestionCache& cache, const std::vector<Nogood>& nogoods, bool first_round) {
  return Search(ws, db, network, order, options, events, cache, nogoods, first_round).Run();
}

}  // namespace tenon::planner
