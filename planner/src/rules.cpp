// The paper's rules: operation constraints (section 4.3), the confidence
// update (4.4) and the three heuristics (4.5).

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
#include <span>
#include <tuple>

#include "tenon/planner/rulebase.hpp"

#include "number_text.hpp"
#include "pair_views.hpp"
#include "profiles.hpp"

namespace tenon::planner {

namespace {

GoalNode& Node(GoalNetwork& net, int i) { return net.nodes[static_cast<std::size_t>(i)]; }

// ---- Heuristics --------------------------------------------------------------

void TraceConfidences(RuleContext& ctx, std::span<const int> subgoals) {
  if (!ctx.trace.enabled()) return;
  for (int s : subgoals)
    ctx.trace.Line("  " + Describe(Node(ctx.network, s), ctx.database) + "  " + Num(Node(ctx.network, s).confidence));
}

/// The subgoal with the highest confidence, ties going to the last enumerated.
int Best(const GoalNetwork& net, std::span<const int> subgoals) {
  int best = -1;
  for (int s : subgoals) {
    const GoalNode& n = net.nodes[static_cast<std::size_t>(s)];
    if (best < 0) {
      best = s;
      continue;
    }
    const GoalNode& b = net.nodes[static_cast<std::size_t>(best)];
    if (n.confidence > b.confidence + 1e-12 ||
        (std::abs(n.confidence - b.confidence) <= 1e-12 && n.enumeration_index > b.enumeration_index))
      best = s;
  }
  return best;
}

class ClosenessOfFit : public HeuristicRule {
 public:
  std::string_view Name() const override { return "closeness-of-fit"; }
  void Apply(int goal, RuleContext& ctx) const override {
    ObjectGoal& g = ctx.network.Goal(Node(ctx.network, goal).task);
    const Operation op = Node(ctx.network, g.subgoals.empty() ? goal : g.subgoals[0]).operation;
    if (g.subgoals.size() < 2 || !Spec(op).Insertion()) return;
    double best = std::numeric_limits<double>::infinity();
    for (int s : g.subgoals) best = std::min(best, Node(ctx.network, s).size_difference);
    std::vector<int> promoted;
    for (int s : g.subgoals)
      if (Node(ctx.network, s).size_difference <= best + 1e-9 * std::max(1.0, std::abs(best))) promoted.push_back(s);
    if (!Reweight(ctx.network, g.subgoals, promoted)) return;
    g.heuristics_applied.emplace_back(Name());
    ctx.trace.Line("Heuristic closeness-of-fit applies to object level goal " + g.description +
                   " and modifies the confidence rates of subgoals as follows:");
    TraceConfidences(ctx, g.subgoals);
  }
};

/// Pairs of detail kinds that fit into each other (a groove takes a flange).
bool Complementary(const std::string& a, const std::string& b) {
  static const std::set<std::pair<std::string, std::string>> kPairs = {
      {"groove", "flange"}, {"groove", "rib"},      {"groove", "tongue"}, {"slot", "tab"},
      {"slot", "key"},      {"keyway", "key"},      {"notch", "tooth"},   {"socket", "plug"},
      {"recess", "boss"},   {"depression", "protrusion"}};
  return kPairs.count({a, b}) || kPairs.count({b, a});
}

class DistinguishingFeatures : public HeuristicRule {
 public:
  std::string_view Name() const override { return "find-distinguishing-feature"; }
  void Apply(int goal, RuleContext& ctx) const override {
    ObjectGoal& g = ctx.network.Goal(Node(ctx.network, goal).task);
    if (g.subgoals.size() < 2) return;
    const int best = Best(ctx.network, g.subgoals);
    const GoalNode& cand = Node(ctx.network, best);
    if (ctx.trace.enabled())
      ctx.trace.Line("Heuristic find-distinguishing-feature applies to feature level subgoal: " +
                     Describe(cand, ctx.database) + ".");
    // The simulated sensor inspects both parts of the operation and reports
    // the features the database did not have.
    std::set<int> objects;
    for (const MatingPair& p : cand.mating) objects.insert({p.first.object, p.second.object});
    for (int o : objects) {
      for (FeatureId f : ctx.database.Sense(o)) {
        if (!ctx.trace.enabled()) continue;
        const Feature& feat = ctx.database.feature(f);
        std::string where;
        for (FeatureId r : ctx.database.Related(f)) where += (where.empty() ? "" : ", ") + ctx.database.Name(r);
        ctx.trace.Line("  the sensor reveals " + ctx.database.Name(f) + " (" + std::string(ToString(feat.type)) +
                       (feat.DetailKind().empty() ? "" : ", " + feat.DetailKind()) + ")" +
                       (where.empty() ? "" : " related to " + where));
      }
    }
    // Complementary details beside both mating features of a pair are
    // evidence for the candidate.
    bool evidence = false;
    for (const MatingPair& p : cand.mating) {
      for (FeatureId a : ctx.database.Related(p.first))
        for (FeatureId b : ctx.database.Related(p.second)) {
          const std::string ka = ctx.database.feature(a).DetailKind(), kb = ctx.database.feature(b).DetailKind();
          if (!ka.empty() && !kb.empty() && Complementary(ka, kb)) {
            if (!evidence)
              ctx.trace.Line("  " + ctx.database.Name(a) + " (" + ka + ") and " + ctx.database.Name(b) +
                             " (" + kb + ") are complementary");
            evidence = true;
          }
        }
    }
    if (!evidence || !Reweight(ctx.network, g.subgoals, {best})) return;
    g.heuristics_applied.emplace_back(Name());
    ctx.trace.Line("The confidence rates of all the feature-level subgoals of " + g.description +
                   " are modified as follows:");
    TraceConfidences(ctx, g.subgoals);
  }
};

class FeatureSymmetry : public HeuristicRule {
 public:
  std::string_view Name() const override { return "feature-symmetry"; }
  void Apply(int goal, RuleContext& ctx) const override {
    ObjectGoal& g = ctx.network.Goal(Node(ctx.network, goal).task);
    if (g.subgoals.size() < 2) return;
    auto colour = [&](FeatureId f) {
      return ctx.database.SymmetryColours(f.object)[static_cast<std::size_t>(f.feature)];
    };
    // Candidates alike up to symmetric features of the same object form a
    // class: a candidate's signature is its pairs' (object, colour) quads,
    // sorted. The signatures go into one array and the candidates are
    // sorted by them (stably: a class keeps the subgoals' order), one
    // allocation a goal instead of one a candidate (a goal may have
    // hundreds).
    using Quad = std::array<int, 4>;
    std::vector<Quad> quads;
    std::vector<std::pair<std::size_t, std::size_t>> ranges;  // each subgoal's quads
    ranges.reserve(g.subgoals.size());
    for (int s : g.subgoals) {
      const std::size_t begin = quads.size();
      for (const MatingPair& p : Node(ctx.network, s).mating)
        quads.push_back({p.first.object, colour(p.first), p.second.object, colour(p.second)});
      std::sort(quads.begin() + static_cast<std::ptrdiff_t>(begin), quads.end());
      ranges.emplace_back(begin, quads.size());
    }
    auto signature = [&](std::size_t i) {
      return std::span<const Quad>(quads.data() + ranges[i].first, ranges[i].second - ranges[i].first);
    };
    auto less = [](std::span<const Quad> a, std::span<const Quad> b) {
      return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
    };
    std::vector<std::size_t> by_signature(g.subgoals.size());
    std::iota(by_signature.begin(), by_signature.end(), std::size_t{0});
    std::stable_sort(by_signature.begin(), by_signature.end(),
                     [&](std::size_t a, std::size_t b) { return less(signature(a), signature(b)); });
    std::vector<std::pair<int, int>> deferred;  // (subgoal, kept alternative)
    std::vector<int> members;
    for (std::size_t i = 0; i < by_signature.size();) {
      std::size_t j = i + 1;
      while (j < by_signature.size() && !less(signature(by_signature[i]), signature(by_signature[j]))) ++j;
      if (j - i >= 2) {
        members.clear();
        for (std::size_t k = i; k < j; ++k) members.push_back(g.subgoals[by_signature[k]]);
        const int keep = Best(ctx.network, members);
        for (int s : members)
          if (s != keep) deferred.emplace_back(s, keep);
      }
      i = j;
    }
    if (deferred.empty()) return;
    std::sort(deferred.begin(), deferred.end(), [&](auto a, auto b) {
      return Node(ctx.network, a.first).enumeration_index > Node(ctx.network, b.first).enumeration_index;
    });
    g.heuristics_applied.emplace_back(Name());
    for (auto [s, keep] : deferred) {
      if (ctx.trace.enabled())
        ctx.trace.Line("Feature level subgoal " + Describe(Node(ctx.network, s), ctx.database) +
                     " is being moved to the list of choice points associated with goal " + g.description +
                     " as there is a symmetrical alternative in " + Describe(Node(ctx.network, keep), ctx.database) + ".");
      g.subgoals.erase(std::find(g.subgoals.begin(), g.subgoals.end(), s));
      g.choice_points.push_back(s);
    }
  }
};

// ---- Constraints beyond the operations' own ------------------------------------

/// An insertion's profile must pass the receiver's (profiles.hpp); the
/// paper's size rule, the operation's own, compares the largest extents only.
class ProfileContainment : public ConstraintRule {
 public:
  std::string_view Name() const override { return "profile-containment"; }
  bool AppliesTo(Operation op) const override { return Spec(op).Insertion(); }
  bool Admits(const std::vector<MatingPair>& mating, const Database& db, const Tolerances& tol,
              std::string* why) const override {
    for (const MatingPair& p : mating) {
      const Feature &in = db.feature(p.first), &out = db.feature(p.second);
      const std::optional<Containment> c = CheckContainment(in, out, tol);
      if (!c || c->passes) continue;
      if (why) *why = ContainmentText(*c, in, db.Name(p.first), out, db.Name(p.second), tol);
      return false;
    }
    return true;
  }
};

}  // namespace

bool Reweight(GoalNetwork& network, std::span<const int> subgoals, const std::vector<int>& promoted) {
  if (promoted.empty() || promoted.size() == subgoals.size()) return false;
  double taken = 0;
  for (int s : subgoals) {
    if (std::find(promoted.begin(), promoted.end(), s) != promoted.end()) continue;
    GoalNode& n = Node(network, s);
    taken += n.confidence / 2;
    n.confidence /= 2;
  }
  const double epsilon = taken / static_cast<double>(promoted.size());
  for (int s : promoted) Node(network, s).confidence += epsilon;
  return true;
}

std::string Describe(const GoalNode& subgoal, const Database& db) {
  const auto& m = subgoal.mating;
  const OperationSpec& spec = Spec(subgoal.operation);
  // The text's pieces, given to `put` in turn: once to measure, once to
  // write, so that the string is allocated once at its size (the network
  // holds one per candidate).
  auto pieces = [&](auto&& put) {
    auto feature = [&](FeatureId f, bool with_object) {
      put("feature ");
      put(db.feature(f).name);
      if (with_object) {
        put(" of ");
        put(db.object(f.object).name);
      }
    };
    put("(");
    put(spec.Name());
    for (std::size_t i = 0; i < m.size(); ++i) {
      put(i == 0 ? " " : " and ");
      feature(m[i].first, i == 0);
      put(" ");
      put(spec.DescriptionJoiner());
      put(" ");
      feature(m[i].second, i == 0);
    }
    put(")");
  };
  std::size_t size = 0;
  pieces([&](std::string_view piece) { size += piece.size(); });
  std::string out;
  out.reserve(size);
  pieces([&](std::string_view piece) { out += piece; });
  return out;
}

bool Consumes(Operation op, const MatingPair& pair, const Database& db, const Tolerances& tol) {
  return Spec(op).Consumes(db.feature(pair.first), db.feature(pair.second), tol);
}

bool Rulebase::Admits(Operation op, const std::vector<MatingPair>& mating, const Database& db,
                      const Tolerances& tol, std::size_t* failed, std::string* why) const {
  // The operation's own constraints first, then the rules added to the
  // rulebase that speak about it; `failed` counts through both.
  const OperationSpec& spec = Spec(op);
  // Enumeration is the hot path: the views go on the stack.
  std::array<PairView, 2> buffer;
  std::vector<PairView> more;
  std::span<const PairView> views;
  if (mating.size() <= buffer.size()) {
    for (std::size_t i = 0; i < mating.size(); ++i) buffer[i] = View(mating[i], db);
    views = {buffer.data(), mating.size()};
  } else {
    more = Views(mating, db);
    views = more;
  }
  const int own = spec.ConstraintCount();
  for (int k = 0; k < own; ++k) {
    if (spec.Admits(k, views, tol, why)) continue;
    if (failed) *failed = static_cast<std::size_t>(k);
    return false;
  }
  for (std::size_t r = 0; r < constraints_.size(); ++r) {
    if (!constraints_[r]->AppliesTo(op) || constraints_[r]->Admits(mating, db, tol, why)) continue;
    if (failed) *failed = static_cast<std::size_t>(own) + r;
    return false;
  }
  return true;
}

Rulebase Rulebase::Default() {
  Rulebase rb;
  rb.AddConstraint(std::make_unique<ProfileContainment>());
  rb.AddHeuristic(std::make_unique<ClosenessOfFit>());
  rb.AddHeuristic(std::make_unique<DistinguishingFeatures>());
  rb.AddHeuristic(std::make_unique<FeatureSymmetry>());
  return rb;
}

}  // namespace tenon::planner
