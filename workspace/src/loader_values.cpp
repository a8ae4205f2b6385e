// Typed values of the document tree: numbers, bools, names, vectors, lists
// of names, maps with known keys, ranges and poses, each reported at its
// place when it is not what the format says.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "loader_internal.hpp"
#include "tenon/core/text.hpp"

namespace tenon::loader {

bool IsName(std::string_view s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string Echo(std::string_view s) {
  // The text is UTF-8 (CheckBytes): other scripts are printed as written,
  // control characters as '?'; at most 60 characters.
  std::string out;
  std::size_t chars = 0, i = 0;
  for (; i < s.size() && chars < 60; ++chars) {
    const auto u = static_cast<unsigned char>(s[i]);
    const std::size_t len = u < 0x80 ? 1 : (u & 0xE0) == 0xC0 ? 2 : (u & 0xF0) == 0xE0 ? 3 : 4;
    if (u < 0x80)
      out += (u >= 0x20 && u < 0x7f) ? s[i] : '?';
    else
      out.append(s.substr(i, len));
    i += len;
  }
  if (i < s.size()) out += "...";
  return out;
}

std::string JoinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

std::optional<double> Values::Number(const Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    Error(n, what + ": expected a number, found " + (n.IsSequence() ? "a list" : n.IsMap() ? "a map" : "nothing"));
    return std::nullopt;
  }
  const std::string_view s = n.Text();
  if (n.Quoted()) {
    Error(n, what + ": expected a number, found the quoted string \"" + Echo(s) + "\"");
    return std::nullopt;
  }
  const std::string lower = Lower(s);
  if (lower == ".nan" || lower == "nan" || lower == ".inf" || lower == "+.inf" ||
      lower == "-.inf" || lower == "inf" || lower == "-inf" || lower == "infinity") {
    Error(n, what + ": must be a finite number, found " + Echo(s));
    return std::nullopt;
  }
  double value = 0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (begin == end || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    Error(n, what + ": expected a number, found \"" + Echo(s) + "\"");
    return std::nullopt;
  }
  if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
    Error(n, what + ": must be a finite number, found " + Echo(s));
    return std::nullopt;
  }
  return value;
}

std::optional<double> Values::Positive(const Node& n, const std::string& what) {
  auto v = Number(n, what);
  if (v && *v <= 0) {
    Error(n, what + ": must be greater than 0, found " + Echo(n.Text()));
    return std::nullopt;
  }
  return v;
}

std::optional<double> Values::Length(const Node& n, const std::string& what) {
  auto v = Positive(n, what);
  if (v && *v > kMaxCoordinate) {
    Error(n, what + ": " + Echo(n.Text()) + " is beyond the bound of lengths (at most 1e9 in the file's unit)");
    return std::nullopt;
  }
  return v;
}

std::optional<Eigen::Vector3d> Values::Point(const Node& n, const std::string& what) {
  auto v = Vector(n, what, false);
  if (v && v->cwiseAbs().maxCoeff() > kMaxCoordinate) {
    Error(n, what + ": a coordinate beyond the bound (|x| at most 1e9 in the file's unit)");
    return std::nullopt;
  }
  return v;
}

std::optional<bool> Values::Bool(const Node& n, const std::string& what) {
  if (n.IsScalar() && !n.Quoted()) {
    const std::string_view s = n.Text();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  Error(n, what + ": expected true or false" +
               (n.IsScalar() ? ", found \"" + Echo(n.Text()) + "\"" : std::string()));
  return std::nullopt;
}

std::optional<std::string> Values::String(const Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    Error(n, what + ": expected a string");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::string> Values::Name(const Node& n, const std::string& what) {
  auto s = String(n, what);
  if (s && s->size() > kMaxNameLength) {
    Error(n, what + ": a name of " + std::to_string(s->size()) + " characters; names have at most " +
                 std::to_string(kMaxNameLength) + " (\"" + Echo(*s) + "\")");
    return std::nullopt;
  }
  if (s && !IsName(*s)) {
    Error(n, what + ": \"" + Echo(*s) + "\" is not a name (a letter, then letters, digits, _ or -)");
    return std::nullopt;
  }
  return s;
}

std::optional<Eigen::Vector3d> Values::Vector(const Node& n, const std::string& what, bool allow_axis_word) {
  if (allow_axis_word && n.IsScalar()) {
    static const std::map<std::string, Eigen::Vector3d> kWords = {
        {"l-axis", Eigen::Vector3d::UnitX()},      {"w-axis", Eigen::Vector3d::UnitY()},
        {"h-axis", Eigen::Vector3d::UnitZ()},      {"neg-l-axis", -Eigen::Vector3d::UnitX()},
        {"neg-w-axis", -Eigen::Vector3d::UnitY()}, {"neg-h-axis", -Eigen::Vector3d::UnitZ()},
    };
    auto it = kWords.find(Lower(n.Text()));
    if (it != kWords.end()) return it->second;
    Error(n, what + ": expected [x, y, z] or an axis word (l-axis, w-axis, h-axis, neg-l-axis, "
                    "neg-w-axis, neg-h-axis), found \"" + Echo(n.Text()) + "\"");
    return std::nullopt;
  }
  if (!n.IsSequence() || n.size() != 3) {
    Error(n, what + ": expected a list of 3 numbers" +
                 (n.IsSequence() ? ", found " + std::to_string(n.size()) : std::string()));
    return std::nullopt;
  }
  Eigen::Vector3d v;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    auto x = Number(n[i], what + "[" + std::to_string(i) + "]");
    if (x) v[static_cast<Eigen::Index>(i)] = *x; else ok = false;
  }
  if (!ok) return std::nullopt;
  return v;
}

std::vector<std::string> Values::NameList(const Node& n, const std::string& what) {
  std::vector<std::string> out;
  if (n.IsScalar()) {
    if (auto s = Name(n, what)) out.push_back(*s);
    return out;
  }
  if (!n.IsSequence()) {
    Error(n, what + ": expected a list of names");
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i)
    if (auto s = Name(n[i], what + "[" + std::to_string(i) + "]")) out.push_back(*s);
  return out;
}

bool Values::CheckMap(const Node& n, const std::string& what, const std::set<std::string>& allowed) {
  if (!n.IsMap()) {
    Error(n, what + ": expected a map");
    return false;
  }
  const std::size_t count = n.size();
  std::unordered_map<std::string_view, int> seen;
  for (std::size_t i = 0; i < count; ++i) {
    const Node key = n.Key(i);
    if (!key.IsScalar()) {
      Error(key, what + ": keys must be plain strings");
      continue;
    }
    const std::string_view k = key.Text();
    // A duplicate is looked for among the keys before it: maps are small,
    // except `objects` and the like, which get an index.
    int first_line = 0;
    if (count > 32) {
      auto [it, inserted] = seen.emplace(k, 0);
      if (!inserted) first_line = it->second;
      else it->second = key.Line();
    } else {
      for (std::size_t j = 0; j < i; ++j) {
        const Node other = n.Key(j);
        if (other.IsScalar() && other.Text() == k) {
          first_line = other.Line();
          break;
        }
      }
    }
    if (first_line != 0) {
      Error(key, what + ": duplicate key `" + Echo(k) + "` (first given on line " + std::to_string(first_line) + ")");
      continue;
    }
    if (!allowed.empty() && !allowed.count(std::string(k)) && k.rfind("x-", 0) != 0) {
      std::vector<std::string> words(allowed.begin(), allowed.end());
      Error(key, what + ": unknown key `" + Echo(k) + "` (expected one of: " + JoinWords(words) + ")");
    }
  }
  return true;
}

std::optional<Range> Values::ReadRange(const Node& n, const std::string& what, Ends ends) {
  if (!n.IsSequence() || n.size() != 2) {
    Error(n, what + ": expected a list [min, max]");
    return std::nullopt;
  }
  const bool positive = ends == Ends::kPositive;
  auto lo = positive ? Positive(n[0], what + " min") : Number(n[0], what + " min");
  auto hi = positive ? Positive(n[1], what + " max") : Number(n[1], what + " max");
  if (!lo || !hi) return std::nullopt;
  if (*lo > *hi) {
    Error(n, what + ": the range is empty, min " + Echo(n[0].Text()) + " > max " + Echo(n[1].Text()));
    return std::nullopt;
  }
  if (ends == Ends::kNonNegative && *lo < 0) {
    Error(n, what + ": must be 0 or more, found " + Echo(n[0].Text()));
    return std::nullopt;
  }
  return Range{*lo, *hi};
}

void Values::ReadPose(const Node& n, const std::string& what, kinematics::Pose& pose) {
  if (!CheckMap(n, what, {"position", "rotation", "matrix"})) return;
  if (n["matrix"] && (n["position"] || n["rotation"])) {
    Error(n, what + ": give either `matrix` or `position`/`rotation`, not both");
    return;
  }
  if (n["matrix"]) {
    const Node m = n["matrix"];
    if (!m.IsSequence() || m.size() != 4) {
      Error(m, what + ".matrix: expected 4 rows of 4 numbers");
      return;
    }
    Eigen::Matrix4d mat;
    bool ok = true;
    for (std::size_t r = 0; r < 4; ++r) {
      if (!m[r].IsSequence() || m[r].size() != 4) {
        Error(m[r], what + ".matrix row " + std::to_string(r + 1) + ": expected 4 numbers");
        ok = false;
        continue;
      }
      for (std::size_t c = 0; c < 4; ++c) {
        auto v = Number(m[r][c], what + ".matrix[" + std::to_string(r) + "][" + std::to_string(c) + "]");
        if (v) mat(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = *v; else ok = false;
      }
    }
    if (!ok) return;
    if (mat.topRightCorner<3, 1>().cwiseAbs().maxCoeff() > kMaxCoordinate) {
      Error(m, what + ".matrix: a coordinate beyond the bound (|x| at most 1e9 in the file's unit)");
      return;
    }
    // Typed-in matrices carry rounding (0.7071...), so the rotation block is
    // accepted within 1e-4 and then made exactly orthonormal.
    if (!kinematics::IsRigid(mat, 1e-4)) {
      Error(m, what + ".matrix: not a rigid transform (the rotation block must be orthonormal "
                      "with determinant +1 and the last row 0 0 0 1)");
      return;
    }
    const Eigen::Quaterniond q(Eigen::Matrix3d(mat.topLeftCorner<3, 3>()));
    pose = kinematics::PoseFromPositionQuaternion(mat.topRightCorner<3, 1>(),
                                                  Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
    return;
  }
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d wxyz(1, 0, 0, 0);
  if (n["position"]) {
    auto p = Point(n["position"], what + ".position");
    if (!p) return;
    position = *p;
  }
  if (n["rotation"]) {
    const Node r = n["rotation"];
    if (!r.IsSequence() || r.size() != 4) {
      Error(r, what + ".rotation: expected a unit quaternion [w, x, y, z]");
      return;
    }
    for (std::size_t i = 0; i < 4; ++i) {
      auto v = Number(r[i], what + ".rotation[" + std::to_string(i) + "]");
      if (!v) return;
      wxyz[static_cast<Eigen::Index>(i)] = *v;
    }
    const double norm = wxyz.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      std::ostringstream os;
      os << what << ".rotation: not a unit quaternion (its norm is " << norm << ")";
      Error(r, os.str());
      return;
    }
  }
  pose = kinematics::PoseFromPositionQuaternion(position, wxyz);
}

}  // namespace tenon::loader
