#include "tenon/core/text.hpp"
#include "tenon/workspace/task_language.hpp"
#include "tenon/workspace/operation.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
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
  task.first = w[1];
  task.second = w[3];
  return task;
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
