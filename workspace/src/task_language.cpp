#include "tenon/workspace/task_language.hpp"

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

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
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
    throw InvalidInput(where, "task " + Quote(text) + ": " + why +
                                  " (expected `fit X into Y`, `thread U with V` or "
                                  "`double-insert A into B`)");
  };
  if (w.empty()) return fail("empty instruction");
  const std::string verb = Lower(w[0]);
  Task task;
  task.location = where;
  std::string joiner;
  if (verb == "fit") {
    task.operation = Operation::kFit;
  } else if (verb == "thread") {
    task.operation = Operation::kThread;
  } else if (verb == "double-insert") {
    task.operation = Operation::kDoubleInsert;
  } else {
    return fail("unknown operation `" + w[0].substr(0, 40) + "`");
  }
  if (w.size() != 4) return fail("needs 4 words, found " + std::to_string(w.size()));
  joiner = Lower(w[2]);
  const bool ok_joiner = task.operation == Operation::kThread ? joiner == "with"
                                                              : (joiner == "into" || joiner == "in");
  if (!ok_joiner)
    return fail("`" + w[2].substr(0, 40) + "` cannot join the parts of a " +
                std::string(ToString(task.operation)) + " (use " +
                (task.operation == Operation::kThread ? "`with`" : "`into` or `in`") + ")");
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
