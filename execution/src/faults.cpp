// Faults files (docs/execution.md), read with libfyaml: every problem is
// located by line and column and reported together.

#include "tenon/execution/faults.hpp"

#include <libfyaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>

namespace tenon::execution {

namespace {

constexpr const char* kMotionNames[] = {"move", "path", "oppose", "align", "align-point", "place", "approach",
                                        "place-parallel", "place-perpendicular", "coplanar", "merge", "against"};

bool IsMotion(const std::string& command) {
  return std::find(std::begin(kMotionNames), std::end(kMotionNames), command) != std::end(kMotionNames);
}

/// The commands a fault may strike (empty: any, or none).
bool Fits(FaultKind kind, const std::string& command) {
  switch (kind) {
    case FaultKind::kSlip: return command == "grasp";
    case FaultKind::kDrop: return IsMotion(command);
    case FaultKind::kObstacle: return command == "grasp" || IsMotion(command);
    case FaultKind::kJam: return command == "insert" || command == "double-insert";
    case FaultKind::kCrossThread: return command == "thread";
    case FaultKind::kBlockedFeature: return true;
  }
  return false;
}

std::string Expected(FaultKind kind) {
  switch (kind) {
    case FaultKind::kSlip: return "grasp";
    case FaultKind::kDrop: return "move (or path, or a reorientation command)";
    case FaultKind::kObstacle: return "grasp, move or path (or a reorientation command)";
    case FaultKind::kJam: return "insert or double-insert";
    case FaultKind::kCrossThread: return "thread";
    case FaultKind::kBlockedFeature: return "any";
  }
  return "";
}

/// Reads one document with libfyaml, collecting its diagnostics.
class Document {
 public:
  Document(const std::string& text, const std::string& file) {
    // libfyaml writes each diagnostic as `NAME:LINE:COL: error: MESSAGE`
    // through the output function; the first error is kept.
    fy_diag_cfg dcfg;
    fy_diag_cfg_default(&dcfg);
    dcfg.fp = nullptr;
    dcfg.user = &messages_;
    dcfg.output_fn = [](fy_diag*, void* user, const char* buf, size_t len) { static_cast<std::string*>(user)->append(buf, len); };
    dcfg.colorize = false;
    diag_ = fy_diag_create(&dcfg);
    fy_parse_cfg cfg{};
    cfg.flags = static_cast<fy_parse_cfg_flags>(FYPCF_QUIET | FYPCF_COLLECT_DIAG);
    cfg.diag = diag_;
    doc_ = fy_document_build_from_string(&cfg, text.data(), text.size());
    if (diag_ && fy_diag_got_error(diag_)) {
      const std::size_t at = messages_.find(": error: ");
      int line = 0, column = 0;
      std::string message = "syntax error";
      if (at != std::string::npos) {
        // Back over `:COL` and `:LINE`.
        const std::size_t c = messages_.rfind(':', at - 1);
        const std::size_t l = c == std::string::npos || c == 0 ? std::string::npos : messages_.rfind(':', c - 1);
        if (l != std::string::npos) {
          line = std::atoi(messages_.c_str() + l + 1);
          column = std::atoi(messages_.c_str() + c + 1);
        }
        const std::size_t end = messages_.find('\n', at);
        message = messages_.substr(at + 9, end == std::string::npos ? std::string::npos : end - at - 9);
      }
      error_ = Diagnostic{{file, line, column}, "YAML: " + message};
    }
  }
  ~Document() {
    if (doc_) fy_document_destroy(doc_);
    if (diag_) fy_diag_destroy(diag_);
  }
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;
  fy_node* root() const { return doc_ ? fy_document_root(doc_) : nullptr; }
  const std::optional<Diagnostic>& error() const { return error_; }

 private:
  fy_diag* diag_ = nullptr;
  fy_document* doc_ = nullptr;
  std::optional<Diagnostic> error_;
  std::string messages_;
};

/// Where a node starts: a scalar's token; a collection's first scalar.
SourceLocation Where(fy_node* node, const std::string& file) {
  for (int depth = 0; node && depth < 64; ++depth) {
    if (fy_node_is_scalar(node)) {
      if (fy_token* t = fy_node_get_scalar_token(node))
        if (const fy_mark* m = fy_token_start_mark(t)) return {file, m->line + 1, m->column + 1};
      break;
    }
    void* it = nullptr;
    if (fy_node_is_mapping(node)) {
      fy_node_pair* p = fy_node_mapping_iterate(node, &it);
      node = p ? fy_node_pair_key(p) : nullptr;
    } else if (fy_node_is_sequence(node)) {
      node = fy_node_sequence_iterate(node, &it);
    } else {
      break;
    }
  }
  return {file, 0, 0};
}

std::string Scalar(fy_node* node) {
  size_t len = 0;
  const char* s = node && fy_node_is_scalar(node) ? fy_node_get_scalar(node, &len) : nullptr;
  return s ? std::string(s, len) : std::string();
}

std::optional<double> Number(fy_node* node) {
  const std::string s = Scalar(node);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::string ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kSlip: return "slip";
    case FaultKind::kDrop: return "drop";
    case FaultKind::kObstacle: return "obstacle";
    case FaultKind::kJam: return "jam";
    case FaultKind::kCrossThread: return "cross-thread";
    case FaultKind::kBlockedFeature: return "blocked-feature";
  }
  return "?";
}

std::optional<FaultKind> FindFaultKind(const std::string& name) {
  for (FaultKind k : {FaultKind::kSlip, FaultKind::kDrop, FaultKind::kObstacle, FaultKind::kJam, FaultKind::kCrossThread,
                      FaultKind::kBlockedFeature})
    if (ToString(k) == name) return k;
  return std::nullopt;
}

std::vector<Fault> ParseFaults(const std::string& text, const std::string& file, const FaultScope& scope) {
  // libfyaml builds no document from a stream without one (blank, or
  // comments only): that is a file with no faults.
  {
    std::istringstream lines(text);
    std::string line;
    bool content = false;
    while (!content && std::getline(lines, line)) {
      const auto first = line.find_first_not_of(" \t\r");
      content = first != std::string::npos && line[first] != '#';
    }
    if (!content) return {};
  }
  Document doc(text, file);
  if (doc.error()) throw InvalidInput({*doc.error()});
  std::vector<Diagnostic> problems;
  std::vector<Fault> faults;
  fy_node* root = doc.root();
  if (!root) return faults;  // an empty file (or comments only): no faults
  if (!fy_node_is_sequence(root)) {
    throw InvalidInput(Where(root, file), "a faults file is a list of faults, each {step: N, command: NAME, fault: KIND, ...}");
  }
  void* it = nullptr;
  while (fy_node* entry = fy_node_sequence_iterate(root, &it)) {
    const SourceLocation at = Where(entry, file);
    if (!fy_node_is_mapping(entry)) {
      problems.push_back({at, "a fault is a mapping {step: N, command: NAME, fault: KIND, ...}"});
      continue;
    }
    Fault f;
    f.location = at;
    bool ok = true;
    auto problem = [&](fy_node* n, std::string message) {
      problems.push_back({n ? Where(n, file) : at, std::move(message)});
      ok = false;
    };
    fy_node* step_node = nullptr;
    fy_node* command_node = nullptr;
    fy_node* fault_node = nullptr;
    fy_node* feature_node = nullptr;
    void* pit = nullptr;
    while (fy_node_pair* p = fy_node_mapping_iterate(entry, &pit)) {
      fy_node* key = fy_node_pair_key(p);
      fy_node* value = fy_node_pair_value(p);
      const std::string k = Scalar(key);
      if (k == "step") {
        step_node = value;
        const auto v = Number(value);
        if (!v || *v != std::floor(*v) || *v < 1 || *v > 1e6)
          problem(value, "`step` must be a whole number >= 1, the step's position in the plan; found `" + Scalar(value) + "`");
        else
          f.step = static_cast<int>(*v);
      } else if (k == "command") {
        command_node = value;
        f.command = Scalar(value);
      } else if (k == "fault") {
        fault_node = value;
        if (auto kind = FindFaultKind(Scalar(value)))
          f.kind = *kind;
        else
          problem(value, "unknown fault `" + Scalar(value) + "`: expected slip, drop, obstacle, jam, cross-thread or blocked-feature");
      } else if (k == "persistent") {
        const std::string v = Scalar(value);
        if (v == "true") f.persistent = true;
        else if (v == "false") f.persistent = false;
        else problem(value, "`persistent` must be true or false; found `" + v + "`");
      } else if (k == "object") {
        f.object = Scalar(value);
        if (f.object.empty()) problem(value, "`object` must be a name");
      } else if (k == "feature") {
        feature_node = value;
        f.feature = Scalar(value);
      } else if (k == "pose") {
        fy_node* pos = fy_node_is_mapping(value) ? fy_node_mapping_lookup_by_string(value, "position", FY_NT) : nullptr;
        std::vector<double> xyz;
        void* sit = nullptr;
        if (pos && fy_node_is_sequence(pos))
          while (fy_node* c = fy_node_sequence_iterate(pos, &sit))
            if (auto v = Number(c)) xyz.push_back(*v);
        if (xyz.size() != 3) {
          problem(value, "`pose` must be {position: [x, y, z]}");
        } else {
          kinematics::Pose pose = kinematics::Pose::Identity();
          pose.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
          f.pose = pose;
        }
      } else {
        problem(key, "unknown key `" + k + "` in a fault: expected step, command, fault, persistent, object, pose or feature");
      }
    }
    if (!step_node) problem(nullptr, "a fault needs `step`");
    if (!fault_node) problem(nullptr, "a fault needs `fault`");
    if (!ok) continue;
    const int steps = static_cast<int>(scope.commands.size());
    if (f.step > steps) {
      problem(step_node, "step " + std::to_string(f.step) + " does not exist: the plan has " + std::to_string(steps) +
                             (steps == 1 ? " step" : " steps"));
      continue;
    }
    const auto& names = scope.commands[static_cast<std::size_t>(f.step - 1)];
    if (command_node) {
      const bool named = std::find(names.begin(), names.end(), f.command) != names.end() ||
                         f.command == "move" || f.command == "path";
      if (!named) {
        std::string list;
        for (const auto& c : names) list += (list.empty() ? "" : ", ") + c;
        problem(command_node, "step " + std::to_string(f.step) + " has no command `" + f.command + "`: its commands are " + list + " (and move, path)");
        continue;
      }
      if (!Fits(f.kind, f.command)) {
        problem(command_node, "a " + ToString(f.kind) + " fault cannot strike `" + f.command + "`: it strikes " + Expected(f.kind));
        continue;
      }
    } else if (f.kind != FaultKind::kBlockedFeature) {
      problem(nullptr, "a " + ToString(f.kind) + " fault needs `command` (" + Expected(f.kind) + ")");
      continue;
    }
    if (f.kind == FaultKind::kBlockedFeature && f.feature.empty()) {
      problem(nullptr, "a blocked-feature fault needs `feature: OBJECT.FEATURE`");
      continue;
    }
    if (!f.feature.empty() && std::find(scope.features.begin(), scope.features.end(), f.feature) == scope.features.end()) {
      problem(feature_node, "no feature `" + f.feature + "` in the workspace (expected OBJECT.FEATURE)");
      continue;
    }
    faults.push_back(f);
  }
  if (!problems.empty()) throw InvalidInput(std::move(problems));
  return faults;
}

std::vector<Fault> LoadFaults(const std::string& path, const FaultScope& scope) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(SourceLocation{path, 0, 0}, "cannot read the faults file");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > (1u << 22)) throw InvalidInput(SourceLocation{path, 0, 0}, "faults file too large (over 4 MiB)");
  return ParseFaults(text.str(), path, scope);
}

}  // namespace tenon::execution
