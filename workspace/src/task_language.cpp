#include "tenon/core/text.hpp"
#include "tenon/workspace/task_language.hpp"
#include "tenon/workspace/operation.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>
#include <string>
#include <vector>

namespace tenon {

namespace {

std::vector<std::string> Words(std::string_view text) {
  std::vector<std::string> words;
  std::string current;
  for (char c : text) {
    if (c == ' ' || c == '\t') {
      if (!current.empty()) words.push_back(std::move(current)), current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) words.push_back(std::move(current));
  return words;
}

std::string Quote(std::string_view s) {
  // Printable, bounded echo of user text for messages.
  std::string out = "\"";
  for (char c : s.substr(0, 80)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  if (s.size() > 80) out += "...";
  return out + "\"";
}

}  // namespace

Task ParseInstruction(std::string_view text, const SourceLocation& where) {
  const std::vector<std::string> w = Words(text);
  const auto fail = [&](const std::string& why) -> Task {
    std::string forms;
    const std::vector<Operation> ops = AllOperations();
    for (std::size_t i = 0; i < ops.size(); ++i)
      forms += std::string(i == 0 ? "" : i + 1 == ops.size() ? " or " : ", ") + "`" + std::string(Spec(ops[i]).Usage()) + "`";
    throw InvalidInput(where, "task " + Quote(text) + ": " + why + " (expected " + forms + ")");
  };
  if (w.empty()) return fail("empty instruction");
  const std::string verb = Lower(w[0]);
  Task task;
  task.location = where;
  const std::optional<Operation> op = FindOperation(verb);
  if (!op) return fail("unknown operation `" + w[0].substr(0, 40) + "`");
  task.operation = *op;
  if (w.size() != 4) return fail("needs 4 words, found " + std::to_string(w.size()));
  const std::string joiner = Lower(w[2]);
  const std::vector<std::string_view> joiners = Spec(*op).Joiners();
  if (std::find(joiners.begin(), joiners.end(), joiner) == joiners.end()) {
    std::string use;
    for (std::size_t i = 0; i < joiners.size(); ++i)
      use += std::string(i == 0 ? "" : i + 1 == joiners.size() ? " or " : ", ") + "`" + std::string(joiners[i]) + "`";
    return fail("`" + w[2].substr(0, 40) + "` cannot join the parts of a " + std::string(ToString(task.operation)) +
                " (use " + use + ")");
  }
  // An operand is OBJECT or OBJECT.FEATURE (names have no dots).
  auto operand = [&](const std::string& word, std::string& object, std::string& feature) {
    const std::size_t dot = word.find('.');
    object = word.substr(0, dot);
    if (dot == std::string::npos) return;
    feature = word.substr(dot + 1);
    if (object.empty() || feature.empty() || feature.find('.') != std::string::npos)
      fail("`" + word.substr(0, 80) + "` is neither an object nor OBJECT.FEATURE");
  };
  operand(w[1], task.first, task.first_feature);
  operand(w[3], task.second, task.second_feature);
  return task;
}

std::string InstructionText(const Task& task) {
  auto operand = [](const std::string& object, const std::string& feature) {
    return feature.empty() ? object : object + "." + feature;
  };
  return std::string(ToString(task.operation)) + " " + operand(task.first, task.first_feature) + " " +
         std::string(Spec(task.operation).Joiners().front()) + " " + operand(task.second, task.second_feature);
}

int PinnedFeature(const Object& object, std::string_view name) {
  if (name.empty()) return -1;
  const int found = MatchName(object.features.size(), [&](std::size_t i) -> const std::string& { return object.features[i].name; }, name);
  return found >= 0 ? found : -2;
}

std::optional<FeatureId> FeatureNamed(const Workspace& ws, std::string_view text, std::string* why) {
  const auto dot = text.find('.');
  if (dot == std::string_view::npos) {
    *why = "no such feature (expected OBJECT.FEATURE)";
    return std::nullopt;
  }
  const std::string_view object_name = text.substr(0, dot), feature_name = text.substr(dot + 1);
  const int o = MatchName(ws.objects.size(), [&](std::size_t i) -> const std::string& { return ws.objects[i].name; }, object_name);
  if (o < 0) {
    *why = o == -2 ? "`" + std::string(object_name) + "` matches several objects"
                   : "no such feature (no object named `" + std::string(object_name) + "`)";
    return std::nullopt;
  }
  const Object& object = ws.objects[static_cast<std::size_t>(o)];
  const int f = MatchName(object.features.size(), [&](std::size_t i) -> const std::string& { return object.features[i].name; }, feature_name);
  if (f < 0) {
    *why = f == -2 ? "`" + std::string(feature_name) + "` matches several features of " + object.name
                   : "no such feature (no feature named `" + std::string(feature_name) + "` on " + object.name + ")";
    return std::nullopt;
  }
  return FeatureId{o, f};
}

std::vector<Diagnostic> CheckPinnedFeatures(const Workspace& ws) {
  std::vector<Diagnostic> problems;
  for (std::size_t i = 0; i < ws.tasks.size(); ++i) {
    const Task& t = ws.tasks[i];
    const std::pair<const std::string*, const std::string*> sides[] = {{&t.first, &t.first_feature},
                                                                       {&t.second, &t.second_feature}};
    for (const auto& [object_name, feature] : sides) {
      const Object* object = ws.FindObject(*object_name);
      if (feature->empty() || !object || PinnedFeature(*object, *feature) >= 0) continue;
      problems.push_back({t.location, "task " + std::to_string(i + 1) + " " + Quote(InstructionText(t)) + ": `" +
                                          feature->substr(0, 80) + "` is no feature of " + *object_name +
                                          " (a task names a feature as OBJECT.FEATURE)"});
    }
  }
  return problems;
}

std::pair<int, int> ParseOrderConstraint(std::string_view text, const SourceLocation& where) {
  const std::vector<std::string> w = Words(text);
  const auto number = [&](const std::string& word) {
    int value = 0;
    const char* end = word.data() + word.size();
    auto [ptr, ec] = std::from_chars(word.data(), end, value);
    if (ec != std::errc() || ptr != end || value < 1)
      throw InvalidInput(where, "order " + Quote(text) + ": `" + word.substr(0, 40) +
                                    "` is not a task number (1, 2, ...)");
    return value;
  };
  if (w.size() != 3 || Lower(w[1]) != "precedes")
    throw InvalidInput(where, "order " + Quote(text) + ": expected `I precedes J`");
  return {number(w[0]), number(w[2])};
}

}  // namespace tenon
