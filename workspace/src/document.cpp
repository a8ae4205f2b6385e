// The located document tree (document.hpp), and the choice of reader.

#include "document.hpp"

#include <algorithm>
#include <limits>

namespace tenon::loader {

// --- Node ---------------------------------------------------------------

int Node::Line() const {
  if (!doc_) return 0;
  return doc_->LineColumn(Data().pos).first;
}

int Node::Column() const {
  if (!doc_) return 0;
  return doc_->LineColumn(Data().pos).second;
}

// --- Document -----------------------------------------------------------

Document::Document(std::string_view input) : input_(input), input_size_(input.size()) {
  // About one node in five bytes of a workspace file, one kid each; a plain
  // scalar's text may be copied. Reserving spares the copies of growth.
  nodes_.reserve(input.size() / 5 + 16);
  kids_.reserve(input.size() / 5 + 16);
  arena_.reserve(input.size() / 4 + 16);
  line_starts_.reserve(input.size() / 24 + 16);
  line_starts_.push_back(0);
  unsigned char high = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    high |= static_cast<unsigned char>(input[i]);
    if (input[i] == '\n') line_starts_.push_back(static_cast<std::uint32_t>(i + 1));
  }
  ascii_ = (high & 0x80) == 0;
}

void Document::ReleaseInput() {
  std::size_t size = arena_.size();
  for (const NodeData& d : nodes_)
    if (d.kind() == NodeData::kScalar && !d.in_arena()) size += d.b();
  std::string arena;
  arena.reserve(size);
  arena.append(arena_);
  for (NodeData& d : nodes_) {
    if (d.kind() != NodeData::kScalar || d.in_arena()) continue;
    const std::uint32_t at = static_cast<std::uint32_t>(arena.size());
    arena.append(input_.substr(d.a, d.b()));
    d.a = at;
    d.Set(NodeData::kScalar, d.quoted(), true, d.b());
  }
  arena_ = std::move(arena);
  input_ = {};
}

std::pair<int, int> Document::LineColumn(std::size_t pos) const {
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), pos);
  const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());  // 1-based
  const std::size_t start = line_starts_[line - 1];
  // Columns count characters, not bytes (a UTF-8 continuation byte starts none).
  const std::size_t end = std::min(pos, input_size_);
  if (ascii_) return {static_cast<int>(line), static_cast<int>(end > start ? end - start : 0) + 1};
  int column = 1;
  for (std::size_t i = start; i < end; ++i)
    if ((static_cast<unsigned char>(input_[i]) & 0xC0) != 0x80) ++column;
  return {static_cast<int>(line), column};
}

std::uint32_t Document::AddScalar(std::size_t pos, std::string_view text, bool quoted) {
  NodeData d;
  d.pos = static_cast<std::uint32_t>(pos);
  const char* begin = input_.data();
  bool in_arena = false;
  if (text.data() >= begin && text.data() + text.size() <= begin + input_.size()) {
    d.a = static_cast<std::uint32_t>(text.data() - begin);
  } else {
    in_arena = true;
    d.a = static_cast<std::uint32_t>(arena_.size());
    arena_.append(text);
  }
  d.Set(NodeData::kScalar, quoted, in_arena, static_cast<std::uint32_t>(text.size()));
  nodes_.push_back(d);
  return static_cast<std::uint32_t>(nodes_.size() - 1);
}

std::uint32_t Document::AddNull(std::size_t pos) {
  NodeData d;
  d.pos = static_cast<std::uint32_t>(pos);
  nodes_.push_back(d);
  return static_cast<std::uint32_t>(nodes_.size() - 1);
}

std::uint32_t Document::AddCollection(NodeData::Kind kind, std::size_t pos, const std::uint32_t* kids,
                                      std::size_t count) {
  NodeData d;
  d.pos = static_cast<std::uint32_t>(pos);
  d.a = static_cast<std::uint32_t>(kids_.size());
  d.Set(kind, false, false, static_cast<std::uint32_t>(count));
  kids_.insert(kids_.end(), kids, kids + count);
  nodes_.push_back(d);
  return static_cast<std::uint32_t>(nodes_.size() - 1);
}

// --- limits ---------------------------------------------------------------

namespace {

/// The node where a walk over the tree, aliases followed each time, first
/// passes the limits, in the order the model builder reads it (a map's key
/// before its value); reported and aborted. A tree without aliases was
/// checked by its reader; one with aliases is checked here, by counting
/// first (kids always precede their parent in the node list) and walking
/// only when a limit is passed.
void CheckExpandedSize(const Document& doc, const LoadLimits& limits, Diagnostics& diag) {
  const std::size_t n = doc.NodeCount();
  if (n == 0) return;
  const std::uint64_t cap = static_cast<std::uint64_t>(limits.max_nodes) + 1;
  std::vector<std::uint64_t> expanded(n);
  std::vector<int> height(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const NodeData& d = doc.At(i);
    std::uint64_t total = 1;
    int h = 0;
    if (d.kind() == NodeData::kSequence || d.kind() == NodeData::kMap) {
      for (std::uint32_t k = 0; k < d.b(); ++k) {
        const std::uint32_t kid = doc.Kid(d.a + k);
        total = std::min(cap, total + expanded[kid]);
        h = std::max(h, height[kid] + 1);
      }
    }
    expanded[i] = total;
    height[i] = std::min(h, limits.max_depth + 2);
  }
  const std::uint32_t root_index = doc.RootIndex();
  if (expanded[root_index] < cap && height[root_index] <= limits.max_depth) return;
  std::size_t seen = 0;
  struct Frame {
    std::uint32_t node;
    int depth;
  };
  std::vector<Frame> stack{{root_index, 0}};
  while (!stack.empty()) {
    const Frame f = stack.back();
    stack.pop_back();
    const Node node(&doc, f.node);
    if (++seen > limits.max_nodes) {
      diag.Error(diag.Loc(node.Line(), node.Column()),
                 "the document expands to more than " + std::to_string(limits.max_nodes) +
                     " nodes (aliases counted each time they are used)");
      throw Abort{};
    }
    if (f.depth > limits.max_depth) {
      diag.Error(diag.Loc(node.Line(), node.Column()),
                 "nesting deeper than " + std::to_string(limits.max_depth) + " levels");
      throw Abort{};
    }
    const NodeData& d = doc.At(f.node);
    if (d.kind() == NodeData::kSequence || d.kind() == NodeData::kMap)
      for (std::uint32_t k = d.b(); k-- > 0;) stack.push_back({doc.Kid(d.a + k), f.depth + 1});
  }
}

}  // namespace

void ReadDocument(std::string_view text, const LoadLimits& limits, Diagnostics& diag, Document& doc,
                  ReadReport& report) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool json = first != std::string_view::npos && text[first] == '{';
  if (json && ReadJson(text, limits, doc)) return;
  if (doc.NodeCount() != 0) doc = Document(text);  // a JSON attempt left nodes behind
  if (!ReadYaml(text, limits, diag, doc, report)) {
    // A file that looks like JSON is neither: say both.
    const std::string prefix = "not valid YAML: ";
    if (json && !diag.errors().empty() && diag.errors().back().message.rfind(prefix, 0) == 0)
      diag.errors().back().message = "not valid JSON (nor YAML): " + diag.errors().back().message.substr(prefix.size());
    throw Abort{};
  }
  if (report.has_alias) CheckExpandedSize(doc, limits, diag);
}

}  // namespace tenon::loader
