// Building the model from the located document tree: the top level, the
// tolerances, classes, objects and their features, the tasks, the order and
// the relations. The feature graph, the sizes and the robot keys are their
// own files' jobs (loader_internal.hpp).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "loader_internal.hpp"
#include "tenon/core/text.hpp"
#include "tenon/workspace/operation.hpp"
#include "tenon/workspace/task_language.hpp"
#include "tenon/workspace/units.hpp"

namespace tenon::loader {

namespace {

namespace fs = std::filesystem;

/// The dimension keys each feature type requires (the feature-type table).
std::vector<std::string> DimensionKeys(FeatureType type) {
  const FeatureTypeTraits& t = Traits(type);
  std::vector<std::string> keys;
  for (int i = 0; i < t.dimension_count; ++i) keys.emplace_back(ToString(t.dimensions[static_cast<std::size_t>(i)]));
  return keys;
}

const std::set<std::string> kObjectKeys = {"shape", "size", "box", "volume", "area", "pose", "fixed",
                                           "mesh", "features", "class", "mass", "friction"};

class ModelBuilder {
 public:
  ModelBuilder(std::string base_dir, Values& values) : base_dir_(std::move(base_dir)), v_(values) {}
  void Build(const Document& doc, Workspace& ws);

 private:
  void ReadTolerances(const Node& n, Tolerances& t);
  void ReadClasses(const Node& n);
  std::optional<Layers> ClassLayers(const std::string& class_name, const Node& where);
  void ReadObject(const std::string& name, const Node& key, const Node& n, Object& object);
  std::optional<Feature> ReadFeature(const std::string& object, const std::string& name, const Node& key,
                                     const Layers& layers);
  void FlattenDetails(const Node& n, const std::string& prefix, std::map<std::string, std::string>& out);
  void ReadTasks(const Node& n, Workspace& ws);
  void ReadOrder(const Node& n, Workspace& ws);
  void ReadRelations(const Node& n, Workspace& ws);
  std::optional<EntityRef> ReadEntityRef(const Node& n, const Workspace& ws, bool& named, const std::string& what);

  std::string base_dir_;
  Values& v_;
  std::map<std::string, Node> classes_;
  std::map<std::string, Node> class_keys_;
  std::size_t file_tasks_ = 0;      ///< entries of `tasks` in the file
  std::set<int> rejected_tasks_;    ///< their numbers (from 1) that were reported as bad
  /// Objects whose every feature was read (a task's pin is checked against
  /// them only, so that a bad feature is not reported again at the task).
  std::set<std::string> whole_objects_;
};

void ModelBuilder::ReadTolerances(const Node& n, Tolerances& t) {
  if (!v_.CheckMap(n, "tolerances", {"nearly_equal", "close_fit"})) return;
  for (auto [key, slot] : {std::pair{"nearly_equal", &t.nearly_equal}, std::pair{"close_fit", &t.close_fit}}) {
    if (!n[key]) continue;
    auto v = v_.Number(n[key], std::string("tolerances.") + key);
    if (!v) continue;
    if (*v < 0 || *v >= 1)
      v_.Error(n[key], std::string("tolerances.") + key + ": must lie in [0, 1), found " + Echo(n[key].Scalar()));
    else
      *slot = *v;
  }
}


void ModelBuilder::ReadClasses(const Node& n) {
  if (!v_.CheckMap(n, "classes", {})) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    auto name = v_.Name(it->first, "class name");
    if (!name || classes_.count(*name)) continue;
    if (!v_.CheckMap(it->second, "class " + *name, kObjectKeys)) continue;
    classes_[*name] = it->second;
    class_keys_[*name] = it->first;
  }
}

std::optional<Layers> ModelBuilder::ClassLayers(const std::string& class_name, const Node& where) {
  Layers layers;
  std::vector<std::string> chain;
  std::string current = class_name;
  Node at = where;
  while (!current.empty()) {
    if (std::find(chain.begin(), chain.end(), current) != chain.end()) {
      chain.push_back(current);
      std::string cycle;
      for (const auto& c : chain) cycle += (cycle.empty() ? "" : " -> ") + c;
      v_.Error(at, "class inheritance forms a cycle: " + cycle);
      return std::nullopt;
    }
    auto it = classes_.find(current);
    if (it == classes_.end()) {
      v_.Error(at, "unknown class `" + Echo(current) + "`");
      return std::nullopt;
    }
    chain.push_back(current);
    layers.maps.push_back(it->second);
    const Node parent = it->second["class"];
    if (!parent) break;
    auto pname = v_.Name(parent, "class " + current + ": class");
    if (!pname) return std::nullopt;
    at = parent;
    current = *pname;
  }
  return layers;
}


void ModelBuilder::FlattenDetails(const Node& n, const std::string& prefix,
                            std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
      FlattenDetails(it->second, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      FlattenDetails(n[i], prefix + "." + std::to_string(i), out);
  } else if (n.IsScalar()) {
    out[prefix.empty() ? "value" : prefix] = n.Scalar();
  }
}

std::optional<Feature> ModelBuilder::ReadFeature(const std::string& object, const std::string& name,
                                           const Node& key, const Layers& layers) {
  const std::string what = "feature " + object + "." + name;
  Feature f;
  f.name = name;
  f.location = v_.Loc(key);
  const Node type_node = layers.Get("type");
  if (!type_node) {
    v_.Error(key, what + ": missing `type`");
    return std::nullopt;
  }
  auto type_text = v_.String(type_node, what + ".type");
  if (!type_text) return std::nullopt;
  auto type = ParseFeatureType(Lower(*type_text));
  if (!type) {
    std::vector<std::string> names;
    for (const FeatureTypeTraits& t : AllFeatureTypes()) names.emplace_back(t.name);
    v_.Error(type_node, what + ": unknown feature type `" + Echo(*type_text) + "` (expected one of: " +
                         JoinWords(names) + ")");
    return std::nullopt;
  }
  f.type = *type;
  const std::vector<std::string> dims = DimensionKeys(f.type);
  std::set<std::string> allowed = {"type", "center", "normal", "adjacent", "overlapping",
                                   "inclusive", "encompassing", "hidden", "details",
                                   "chamfer", "grasp"};
  allowed.insert(dims.begin(), dims.end());
  bool ok = true;
  for (const Node& layer : layers.maps) {
    if (!layer.IsMap()) continue;
    for (auto it = layer.begin(); it != layer.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string k = it->first.Scalar();
      if (allowed.count(k) || k.rfind("x-", 0) == 0) continue;
      bool a_dimension = false;
      for (Dimension d : {Dimension::kInternal, Dimension::kDiameter, Dimension::kLength, Dimension::kWidth,
                          Dimension::kDepth, Dimension::kHeight, Dimension::kPitch})
        a_dimension |= k == ToString(d);
      if (a_dimension)
        v_.Error(it->first, what + ": `" + k + "` is not a dimension of a " +
                             std::string(ToString(f.type)) + " (its dimensions are " + JoinWords(dims) + ")");
      else
        v_.Error(it->first, what + ": unknown key `" + Echo(k) + "`");
      ok = false;
    }
  }
  for (const std::string& d : dims) {
    const Node v = layers.Get(d);
    if (!v) {
      v_.Error(key, what + ": a " + std::string(ToString(f.type)) + " needs `" + d + "`");
      ok = false;
      continue;
    }
    if (d == "internal") {
      if (auto b = v_.Bool(v, what + ".internal")) f.internal = *b; else ok = false;
      continue;
    }
    auto x = v_.Length(v, what + "." + d);
    if (!x) {
      ok = false;
      continue;
    }
    if (d == "diameter") f.diameter = *x;
    else if (d == "depth") f.depth = *x;
    else if (d == "length") f.length = *x;
    else if (d == "width") f.width = *x;
    else if (d == "height") f.height = *x;
    else if (d == "pitch") f.pitch = *x;
  }
  if (const Node c = layers.Get("center")) {
    if (auto v = v_.Point(c, what + ".center")) f.center = *v; else ok = false;
  }
  if (const Node nn = layers.Get("normal")) {
    if (auto v = v_.Vector(nn, what + ".normal", true)) {
      if (!std::isfinite(v->norm())) {
        v_.Error(nn, what + ".normal: its length overflows a double when normalised; give the direction "
                         "with smaller numbers (only its direction matters), e.g. [1, 1, 0]");
        ok = false;
      } else if (v->norm() < 1e-9) {
        v_.Error(nn, what + ".normal: the normal axis must not be zero");
        ok = false;
      } else {
        f.normal = v->normalized();
      }
    } else {
      ok = false;
    }
  }
  if (const Node v = layers.Get("adjacent")) f.adjacent = v_.NameList(v, what + ".adjacent");
  if (const Node v = layers.Get("overlapping")) f.overlapping = v_.NameList(v, what + ".overlapping");
  if (const Node v = layers.Get("inclusive")) f.inclusive = v_.NameList(v, what + ".inclusive");
  if (const Node v = layers.Get("encompassing")) {
    if (auto s = v_.Name(v, what + ".encompassing")) f.encompassing = *s;
  }
  if (const Node v = layers.Get("hidden")) {
    if (auto b = v_.Bool(v, what + ".hidden")) f.hidden = *b;
  }
  if (const Node v = layers.Get("details")) FlattenDetails(v, "", f.details);
  if (!ReadFeatureExtras(layers, what, f, v_)) ok = false;
  if (!ok) return std::nullopt;
  return f;
}


void ModelBuilder::ReadObject(const std::string& name, const Node& key, const Node& n,
                        Object& object) {
  const std::string what = "object " + name;
  object.name = name;
  object.location = v_.Loc(key);
  if (!v_.CheckMap(n, what, kObjectKeys)) return;
  Layers layers;
  layers.maps.push_back(n);
  if (n["class"]) {
    auto cname = v_.Name(n["class"], what + ".class");
    if (!cname) return;
    auto cl = ClassLayers(*cname, n["class"]);
    if (!cl) return;
    object.class_name = *cname;
    layers.maps.insert(layers.maps.end(), cl->maps.begin(), cl->maps.end());
  }
  if (const Node v = layers.Get("shape")) {
    if (auto s = v_.String(v, what + ".shape")) object.shape = *s;
  }
  const bool size_given = static_cast<bool>(layers.Get("size")) || static_cast<bool>(layers.Get("box"));
  const bool has_size = ReadSize(layers, what, object, v_);
  for (auto [k, slot] : {std::pair{"volume", &object.volume}, std::pair{"area", &object.area}}) {
    if (const Node v = layers.Get(k)) {
      if (auto x = v_.Positive(v, what + "." + k)) *slot = *x;
    }
  }
  if (const Node v = layers.Get("pose")) v_.ReadPose(v, what + ".pose", object.world_T_object);
  if (const Node v = layers.Get("fixed")) {
    if (auto b = v_.Bool(v, what + ".fixed")) object.fixed = *b;
  }
  ReadObjectExtras(layers, what, object, v_);
  if (const Node v = layers.Get("mesh")) {
    if (auto s = v_.String(v, what + ".mesh")) {
      const fs::path p = fs::path(base_dir_) / *s;
      std::error_code ec;
      if (!fs::is_regular_file(p, ec))
        v_.Error(v, what + ".mesh: no such file: " + Echo(p.string()));
      else
        object.mesh = p.lexically_normal().string();
    }
  }
  // Features: those of the most distant ancestor first, in their file order,
  // then each nearer layer's new ones; a feature's own keys win over the class's.
  std::vector<std::string> names;
  std::map<std::string, Layers> feature_layers;
  std::map<std::string, Node> feature_keys;
  for (auto layer = layers.maps.rbegin(); layer != layers.maps.rend(); ++layer) {
    const Node fs_node = (*layer)["features"];
    if (!fs_node) continue;
    if (!v_.CheckMap(fs_node, what + ".features", {})) continue;
    for (auto it = fs_node.begin(); it != fs_node.end(); ++it) {
      auto fname = v_.Name(it->first, what + " feature name");
      if (!fname) continue;
      if (!feature_layers.count(*fname)) names.push_back(*fname);
      feature_layers[*fname].maps.insert(feature_layers[*fname].maps.begin(), it->second);
      feature_keys[*fname] = it->first;
    }
  }
  std::set<std::string> rejected;
  for (const std::string& fname : names) {
    const Layers& fl = feature_layers[fname];
    bool maps_ok = true;
    for (const Node& m : fl.maps)
      if (!v_.CheckMap(m, "feature " + name + "." + fname, {})) maps_ok = false;
    if (!maps_ok) {
      rejected.insert(fname);
      continue;
    }
    if (auto f = ReadFeature(name, fname, feature_keys[fname], fl))
      object.features.push_back(*f);
    else
      rejected.insert(fname);
  }
  CompleteGraph(object, rejected, v_);
  if (rejected.empty()) whole_objects_.insert(name);
  // Without all its features, a part's box cannot be derived; the bad
  // feature is reported already.
  if (!size_given && rejected.empty()) DeriveSize(object, v_);
  if (!has_size && !object.size_derived) return;
  EstimateVolumeAndArea(object);
}


void ModelBuilder::ReadTasks(const Node& n, Workspace& ws) {
  if (!n.IsSequence()) {
    v_.Error(n, "tasks: expected a list of instructions");
    return;
  }
  // A task rejected here is remembered, so that `order` does not report
  // it again (as out of range, or shifting the numbers after it).
  file_tasks_ = n.size();
  std::size_t size_before = ws.tasks.size();
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (i > 0) {
      if (ws.tasks.size() == size_before) rejected_tasks_.insert(static_cast<int>(i));
      size_before = ws.tasks.size();
    }
    const Node t = n[i];
    const std::string what = "task " + std::to_string(i + 1);
    if (!t.IsScalar()) {
      v_.Error(t, what + ": expected an instruction string such as `fit X into Y`");
      continue;
    }
    try {
      Task task = ParseInstruction(t.Scalar(), v_.Loc(t));
      bool ok = true;
      for (std::string* operand : {&task.first, &task.second}) {
        if (ws.FindObject(*operand)) continue;
        // Instructions are case-insensitive: a unique case-insensitive match is the object.
        const int match = MatchName(ws.objects.size(), [&](std::size_t i) -> const std::string& { return ws.objects[i].name; }, *operand);
        if (match >= 0) {
          *operand = ws.objects[static_cast<std::size_t>(match)].name;
        } else {
          v_.Error(t, what + " \"" + Echo(t.Scalar()) + "\": " +
                       (match == -1 ? "no object named `" + Echo(*operand) + "`"
                                    : "`" + Echo(*operand) + "` matches several objects"));
          ok = false;
        }
      }
      if (ok && task.first == task.second) {
        v_.Error(t, what + " \"" + Echo(t.Scalar()) + "\": an operation needs two different objects");
        ok = false;
      }
      // A pinned feature (`fit refill.body into barrel.bore`) must name one
      // feature of its object, as the planner resolves it (PinnedFeature).
      for (const auto& [object_name, feature] : {std::pair{&task.first, &task.first_feature},
                                                 std::pair{&task.second, &task.second_feature}}) {
        if (!ok || feature->empty() || !whole_objects_.count(*object_name)) continue;
        const Object* object = ws.FindObject(*object_name);
        if (!object || PinnedFeature(*object, *feature) >= 0) continue;
        const bool several = MatchName(object->features.size(), [&](std::size_t i) -> const std::string& { return object->features[i].name; }, *feature) == -2;
        v_.Error(t, what + " \"" + Echo(t.Scalar()) + "\": `" + Echo(*feature) + "` " +
                        (several ? "matches several features of " + *object_name + " (write it as it is named)"
                                   : "is no feature of " + *object_name + " (a task names a feature as OBJECT.FEATURE)"));
        ok = false;
      }
      if (!ok) continue;
      task.text = std::string(ToString(task.operation)) + " " + task.first + " " +
                  std::string(Spec(task.operation).Joiners().front()) + " " + task.second;
      ws.tasks.push_back(std::move(task));
    } catch (const InvalidInput& e) {
      for (const Diagnostic& d : e.diagnostics()) v_.Error(d.location, d.message);
    }
  }
  if (n.size() > 0 && ws.tasks.size() == size_before) rejected_tasks_.insert(static_cast<int>(n.size()));
}

void ModelBuilder::ReadOrder(const Node& n, Workspace& ws) {
  ws.has_order = true;
  if (!n.IsSequence()) {
    v_.Error(n, "order: expected a list of `I precedes J`");
    return;
  }
  const int count = static_cast<int>(rejected_tasks_.empty() ? ws.tasks.size() : file_tasks_);
  std::vector<std::vector<int>> after(static_cast<std::size_t>(count) + 1);
  std::vector<Node> nodes;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Node c = n[i];
    if (!c.IsScalar()) {
      v_.Error(c, "order: expected a string `I precedes J`");
      continue;
    }
    try {
      auto [a, b] = ParseOrderConstraint(c.Scalar(), v_.Loc(c));
      if (rejected_tasks_.count(a) || rejected_tasks_.count(b)) continue;  // that task is reported already
      if (a > count || b > count) {
        v_.Error(c, "order \"" + Echo(c.Scalar()) + "\": there " + (count == 1 ? "is only 1 task" : "are only " + std::to_string(count) + " tasks"));
        continue;
      }
      if (a == b) {
        v_.Error(c, "order \"" + Echo(c.Scalar()) + "\": a task cannot precede itself");
        continue;
      }
      ws.order.emplace_back(a - 1, b - 1);
      nodes.push_back(c);
      after[static_cast<std::size_t>(a)].push_back(b);
    } catch (const InvalidInput& e) {
      for (const Diagnostic& d : e.diagnostics()) v_.Error(d.location, d.message);
    }
  }
  // A cycle makes the order impossible to follow; name it.
  std::vector<int> state(static_cast<std::size_t>(count) + 1, 0), stack;
  std::function<bool(int)> visit = [&](int v) {
    state[static_cast<std::size_t>(v)] = 1;
    stack.push_back(v);
    for (int w : after[static_cast<std::size_t>(v)]) {
      if (state[static_cast<std::size_t>(w)] == 1) {
        std::string cycle;
        auto from = std::find(stack.begin(), stack.end(), w);
        for (auto it = from; it != stack.end(); ++it) cycle += std::to_string(*it) + " precedes ";
        cycle += std::to_string(w);
        v_.Error(nodes.empty() ? n : nodes.back(), "order: the constraints form a cycle: " + cycle);
        return true;
      }
      if (state[static_cast<std::size_t>(w)] == 0 && visit(w)) return true;
    }
    stack.pop_back();
    state[static_cast<std::size_t>(v)] = 2;
    return false;
  };
  for (int v = 1; v <= count; ++v)
    if (state[static_cast<std::size_t>(v)] == 0 && visit(v)) break;
}

std::optional<EntityRef> ModelBuilder::ReadEntityRef(const Node& n, const Workspace& ws, bool& named,
                                               const std::string& what) {
  auto s = v_.String(n, what);
  if (!s) return std::nullopt;
  std::vector<std::string> parts;
  std::string cur;
  for (char c : *s) {
    if (c == '.') parts.push_back(cur), cur.clear(); else cur += c;
  }
  parts.push_back(cur);
  if (parts.size() < 2 || parts.size() > 3) {
    v_.Error(n, what + ": expected OBJECT.FEATURE or OBJECT.FEATURE.ENTITY, found \"" + Echo(*s) + "\"");
    return std::nullopt;
  }
  EntityRef ref{parts[0], parts[1], EntityKind::kPoint};
  named = parts.size() == 3;
  const Object* o = ws.FindObject(ref.object);
  if (!o) {
    v_.Error(n, what + ": no object named `" + Echo(ref.object) + "`");
    return std::nullopt;
  }
  if (!o->FindFeature(ref.feature)) {
    v_.Error(n, what + ": object " + o->name + " has no feature `" + Echo(ref.feature) + "`");
    return std::nullopt;
  }
  if (parts.size() == 3) {
    if (parts[2] == "center") ref.entity = EntityKind::kPoint;
    else if (parts[2] == "axis") ref.entity = EntityKind::kAxis;
    else if (parts[2] == "plane") ref.entity = EntityKind::kPlane;
    else {
      v_.Error(n, what + ": unknown entity `" + Echo(parts[2]) + "` (expected center, axis or plane)");
      return std::nullopt;
    }
  }
  return ref;
}

void ModelBuilder::ReadRelations(const Node& n, Workspace& ws) {
  if (!n.IsSequence()) {
    v_.Error(n, "relations: expected a list");
    return;
  }
  // The entities the file may name for each kind of argument (the first is
  // what a bare feature means): a point is a feature's center, a thread its
  // axis.
  auto file_entities = [](kinematics::ArgumentKind kind) -> std::vector<EntityKind> {
    switch (kind) {
      case kinematics::ArgumentKind::kPoint: return {EntityKind::kPoint};
      case kinematics::ArgumentKind::kPlane: return {EntityKind::kPlane};
      case kinematics::ArgumentKind::kAxisOrPoint: return {EntityKind::kAxis, EntityKind::kPoint};
      case kinematics::ArgumentKind::kAxis:
      case kinematics::ArgumentKind::kThread: return {EntityKind::kAxis};
    }
    return {};
  };
  std::string predicate_list;
  for (const kinematics::PredicateTraits& t : kinematics::AllPredicates()) {
    if (!predicate_list.empty())
      predicate_list += &t == &kinematics::AllPredicates().back() ? " or " : ", ";
    predicate_list += t.name;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Node r = n[i];
    const std::string what = "relation " + std::to_string(i);
    if (!r.IsMap()) {
      v_.Error(r, what + ": expected a map such as {against: [a.f, b.g]}");
      continue;
    }
    if (!v_.CheckMap(r, what, {})) continue;
    Relation rel;
    rel.location = v_.Loc(r);
    std::optional<Predicate> predicate;
    Node args;
    bool ok = true;
    for (auto it = r.begin(); it != r.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
      if (k == "offset" || k == "value") continue;
      if (auto p = kinematics::ParsePredicate(k)) {
        if (predicate) {
          v_.Error(it->first, what + ": one predicate per relation, found a second (`" + k + "`)");
          ok = false;
        }
        predicate = p;
        args = it->second;
      } else if (k.rfind("x-", 0) != 0) {
        v_.Error(it->first, what + ": unknown predicate `" + Echo(k) + "` (expected " + predicate_list + ")");
        ok = false;
      }
    }
    if (!ok) continue;
    if (!predicate) {
      v_.Error(r, what + ": no predicate");
      continue;
    }
    rel.predicate = *predicate;
    const std::string pname(ToString(rel.predicate));
    const kinematics::PredicateTraits& traits = kinematics::Traits(rel.predicate);
    const std::size_t arity = static_cast<std::size_t>(traits.arity);
    if (!args.IsSequence() || args.size() != arity) {
      v_.Error(args, what + " (" + pname + "): takes " + std::to_string(arity) + " arguments" +
                      (args.IsSequence() ? ", found " + std::to_string(args.size()) : std::string()));
      continue;
    }
    for (std::size_t a = 0; a < arity; ++a) {
      bool named = false;
      auto ref = ReadEntityRef(args[a], ws, named, what + " (" + pname + ") argument " + std::to_string(a + 1));
      if (!ref) {
        ok = false;
        continue;
      }
      const kinematics::ArgumentKind kind = traits.arguments[a];
      const std::vector<EntityKind> allowed = file_entities(kind);
      if (!named) {
        ref->entity = allowed[0];
      } else if (std::find(allowed.begin(), allowed.end(), ref->entity) == allowed.end()) {
        std::string expected;
        for (EntityKind e : allowed)
          expected += (expected.empty() ? "" : " or ") +
                      std::string(e == EntityKind::kPoint ? "a point (center)" : e == EntityKind::kAxis ? "an axis" : "a plane");
        v_.Error(args[a], what + " (" + pname + "): argument " + std::to_string(a + 1) + " must be " +
                           expected + ", found ." + std::string(FileWord(ref->entity)));
        ok = false;
        continue;
      }
      if (kind == kinematics::ArgumentKind::kThread) {
        ref->entity = EntityKind::kThread;
        if (ws.FindObject(ref->object)->FindFeature(ref->feature)->type != FeatureType::kThread) {
          v_.Error(args[a], what + " (" + pname + "): " + ref->object + "." + ref->feature + " is not a thread");
          ok = false;
          continue;
        }
      }
      rel.args.push_back(*ref);
    }
    if (!ok) continue;
    bool two_objects = false;
    for (const EntityRef& a : rel.args) two_objects |= a.object != rel.args[0].object;
    if (!two_objects) {
      v_.Error(r, what + " (" + pname + "): relates " + rel.args[0].object +
                   " to itself; a relation must join two objects");
      continue;
    }
    const bool takes_offset = traits.parameter == kinematics::PredicateParameter::kOffset;
    if (r["offset"]) {
      if (!takes_offset)
        v_.Error(r["offset"], what + " (" + pname + "): `offset` applies only to against, coplanar and on-plane");
      else if (auto v = v_.Number(r["offset"], what + ".offset"))
        rel.offset = *v;
    }
    if (traits.parameter == kinematics::PredicateParameter::kValue) {
      if (!r["value"]) {
        v_.Error(r, what + " (distance): needs `value`");
        continue;
      }
      auto v = v_.Number(r["value"], what + ".value");
      if (!v) continue;
      if (*v < 0) {
        v_.Error(r["value"], what + " (distance): `value` must not be negative");
        continue;
      }
      rel.value = *v;
    } else if (r["value"]) {
      v_.Error(r["value"], what + " (" + pname + "): `value` applies only to distance");
      continue;
    }
    ws.relations.push_back(std::move(rel));
  }
}

void ModelBuilder::Build(const Document& doc, Workspace& ws) {
  if (doc.Empty()) {
    v_.Error(v_.Loc(0, 0), "the file is empty; a workspace needs `tenon: 1` and `objects`");
    throw Abort{};
  }
  const Node root = doc.Root();
  if (!v_.CheckMap(root, "workspace", {"tenon", "units", "tolerances", "classes", "objects",
                                       "tasks", "order", "relations", "robot"}))
    throw Abort{};
  if (!root["tenon"]) {
    v_.Error(v_.Loc(1, 1), "missing `tenon: 1` (the format version)");
  } else if (auto v = v_.Number(root["tenon"], "tenon"); v && *v != 1) {
    v_.Error(root["tenon"], "unsupported format version " + Echo(root["tenon"].Text()) +
                                " (this program reads version 1)");
  }
  if (root["units"]) {
    if (auto s = v_.String(root["units"], "units")) {
      ws.units = *s;
      if (!UnitInMm(ws.units))
        v_.Warn(v_.Loc(root["units"]), "units \"" + Echo(ws.units) + "\"" +
                                           " is not a unit Tenon reads (mm, cm, m, in); a part's mass and a built-in "
                                           "arm take the lengths as mm");
    }
  }
  if (root["tolerances"]) ReadTolerances(root["tolerances"], ws.tolerances);
  if (root["classes"]) ReadClasses(root["classes"]);
  const Node objects = root["objects"];
  if (!objects) {
    v_.Error(v_.Loc(1, 1), "missing `objects` (the parts on the bench)");
  } else if (v_.CheckMap(objects, "objects", {})) {
    if (objects.size() == 0) v_.Error(objects, "objects: the workspace has no objects");
    std::unordered_set<std::string> names;
    ws.objects.reserve(objects.size());
    for (auto it = objects.begin(); it != objects.end(); ++it) {
      auto name = v_.Name(it->first, "object name");
      if (!name || !names.insert(*name).second) continue;
      Object object;
      ReadObject(*name, it->first, it->second, object);
      ws.objects.push_back(std::move(object));
    }
  }
  if (root["tasks"]) ReadTasks(root["tasks"], ws);
  if (root["order"]) ReadOrder(root["order"], ws);
  if (root["relations"]) ReadRelations(root["relations"], ws);
  if (root["robot"]) ReadRobot(root["robot"], ws.robot, v_);
}

}  // namespace

void BuildModel(const Document& doc, const std::string& base_dir, Workspace& ws, Values& values) {
  ModelBuilder(base_dir, values).Build(doc, ws);
}

}  // namespace tenon::loader
