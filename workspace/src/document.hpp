#pragma once
// The located document tree: what a workspace file says, before it is read
// into the model. Two readers fill it, libfyaml for YAML (document_yaml.cpp)
// and simdjson for a file that is JSON (document_json.cpp); the model is
// built from the tree alone (loader_model.cpp), so both formats give the
// same workspace and the same located messages.
//
// Internal to the workspace library: no third-party type appears here.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::loader {

/// One node, 12 bytes: a scalar's text (in the input or in the document's
/// arena) or a collection's children (a range of Document::kids_; a map's
/// keys and values alternate). An alias is the node it names, shared.
/// A workspace of 1 MB has about 130,000 nodes, all held while the model is
/// built: the kind and flags share a word with the length.
struct NodeData {
  enum Kind : std::uint8_t { kNull, kScalar, kSequence, kMap };
  /// The largest `b`: a scalar's length or a collection's kids, each less
  /// than twice the input's size (Document::kMaxInput).
  static constexpr std::uint32_t kMaxB = (1u << 28) - 1;

  std::uint32_t pos = 0;  ///< offset of the node's first character in the input
  std::uint32_t a = 0;    ///< scalar: text offset; collection: first kid

  Kind kind() const { return static_cast<Kind>(bits_ >> 30); }
  /// A scalar written quoted (or as a block scalar): a string, never a number.
  bool quoted() const { return (bits_ >> 29) & 1u; }
  /// The text lies in Document::arena_, not in the input.
  bool in_arena() const { return (bits_ >> 28) & 1u; }
  /// Scalar: text length; collection: number of kids.
  std::uint32_t b() const { return bits_ & kMaxB; }

  void Set(Kind kind, bool quoted, bool in_arena, std::uint32_t b) {
    bits_ = static_cast<std::uint32_t>(kind) << 30 | static_cast<std::uint32_t>(quoted) << 29 |
            static_cast<std::uint32_t>(in_arena) << 28 | (b & kMaxB);
  }

 private:
  std::uint32_t bits_ = 0;  ///< kind (2 bits), quoted, in_arena, b (28 bits)
};

class Document;
class Node;

/// A key and its value, as a map's iterator yields them.
struct MapEntry;
class MapIterator;

/// A handle on a node of a Document, or on nothing (a missing key).
class Node {
 public:
  Node() = default;
  Node(const Document* doc, std::uint32_t index) : doc_(doc), index_(index) {}

  explicit operator bool() const { return doc_ != nullptr; }
  bool IsNull() const { return doc_ && Data().kind() == NodeData::kNull; }
  bool IsScalar() const { return doc_ && Data().kind() == NodeData::kScalar; }
  bool IsSequence() const { return doc_ && Data().kind() == NodeData::kSequence; }
  bool IsMap() const { return doc_ && Data().kind() == NodeData::kMap; }
  /// A scalar written in quotes: a string, never a number or a bool.
  bool Quoted() const { return doc_ && Data().quoted(); }
  /// The scalar's text ("" for anything else).
  std::string Scalar() const { return std::string(Text()); }
  std::string_view Text() const;
  /// Entries of a sequence, or of a map (key-value pairs).
  std::size_t size() const;
  /// The i-th entry of a sequence; nothing when out of range.
  Node operator[](std::size_t i) const;
  Node operator[](int i) const { return (*this)[static_cast<std::size_t>(i)]; }
  /// The value of the first key `key` of a map; nothing when absent.
  Node operator[](std::string_view key) const;
  Node operator[](const char* key) const { return (*this)[std::string_view(key)]; }
  Node operator[](const std::string& key) const { return (*this)[std::string_view(key)]; }
  /// A map's i-th key and value.
  Node Key(std::size_t i) const;
  Node Value(std::size_t i) const;
  /// 1-based line and column; 0 when unknown.
  int Line() const;
  int Column() const;

  /// A map's entries, in file order (`it->first` the key, `it->second` the value).
  MapIterator begin() const;
  MapIterator end() const;

  bool Same(const Node& other) const { return doc_ == other.doc_ && index_ == other.index_; }

 private:
  const NodeData& Data() const;
  const Document* doc_ = nullptr;
  std::uint32_t index_ = 0;
};

struct MapEntry {
  Node first;
  Node second;
};

class MapIterator {
 public:
  MapIterator(Node map, std::size_t i) : map_(map), i_(i) {}
  const MapEntry* operator->() const {
    entry_ = {map_.Key(i_), map_.Value(i_)};
    return &entry_;
  }
  const MapEntry& operator*() const { return *operator->(); }
  MapIterator& operator++() {
    ++i_;
    return *this;
  }
  bool operator!=(const MapIterator& other) const { return i_ != other.i_; }

 private:
  Node map_;
  std::size_t i_;
  mutable MapEntry entry_;
};

inline MapIterator Node::begin() const { return MapIterator(*this, 0); }
inline MapIterator Node::end() const { return MapIterator(*this, IsMap() ? size() : 0); }

/// The tree of one YAML or JSON document.
class Document {
 public:
  Node Root() const { return nodes_.empty() ? Node() : Node(this, root_); }
  bool Empty() const { return nodes_.empty() || nodes_[root_].kind() == NodeData::kNull; }

  // --- for the readers ---------------------------------------------------
  /// The largest input a document takes (a node's length and kid count
  /// fit in 28 bits).
  static constexpr std::size_t kMaxInput = std::size_t{1} << 27;
  explicit Document(std::string_view input);
  std::uint32_t AddScalar(std::size_t pos, std::string_view text, bool quoted);
  std::uint32_t AddNull(std::size_t pos);
  /// A collection whose kids are `kids` (map: key, value, key, value, ...).
  std::uint32_t AddCollection(NodeData::Kind kind, std::size_t pos, const std::uint32_t* kids, std::size_t count);
  void SetRoot(std::uint32_t root) { root_ = root; }
  std::size_t NodeCount() const { return nodes_.size(); }
  const NodeData& At(std::uint32_t i) const { return nodes_[i]; }
  std::string_view Input() const { return input_; }
  /// Copies every scalar's text into the arena and forgets the input, so
  /// that its owner may free it while the model is built. Only for an
  /// input of ASCII text (`Ascii()`): the columns are then counted from the
  /// line starts alone.
  void ReleaseInput();
  bool Ascii() const { return ascii_; }
  /// Line and column (1-based) of an input offset.
  std::pair<int, int> LineColumn(std::size_t pos) const;
  std::uint32_t Kid(std::uint32_t i) const { return kids_[i]; }
  std::uint32_t RootIndex() const { return root_; }

 private:
  friend class Node;
  std::string_view input_;
  std::size_t input_size_ = 0;  ///< kept when the input is released
  bool ascii_ = true;           ///< no byte of the input is above 0x7F
  std::vector<NodeData> nodes_;
  std::vector<std::uint32_t> kids_;
  std::string arena_;
  std::vector<std::uint32_t> line_starts_;
  std::uint32_t root_ = 0;
};

// Node's accessors are inline: the loader calls them for every node it
// reads (a 1 MB workspace has about 200,000).

inline const NodeData& Node::Data() const { return doc_->nodes_[index_]; }

inline std::string_view Node::Text() const {
  if (!IsScalar()) return {};
  const NodeData& d = Data();
  return d.in_arena() ? std::string_view(doc_->arena_).substr(d.a, d.b()) : doc_->input_.substr(d.a, d.b());
}

inline std::size_t Node::size() const {
  if (!doc_) return 0;
  const NodeData& d = Data();
  if (d.kind() == NodeData::kSequence) return d.b();
  if (d.kind() == NodeData::kMap) return d.b() / 2;
  return 0;
}

inline Node Node::operator[](std::size_t i) const {
  if (!IsSequence() || i >= Data().b()) return {};
  return Node(doc_, doc_->kids_[Data().a + i]);
}

inline Node Node::operator[](std::string_view key) const {
  if (!IsMap()) return {};
  const NodeData& d = Data();
  for (std::uint32_t k = 0, n = d.b(); k < n; k += 2) {
    const Node key_node(doc_, doc_->kids_[d.a + k]);
    if (key_node.IsScalar() && key_node.Text() == key) return Node(doc_, doc_->kids_[d.a + k + 1]);
  }
  return {};
}

inline Node Node::Key(std::size_t i) const {
  if (!IsMap() || 2 * i >= Data().b()) return {};
  return Node(doc_, doc_->kids_[Data().a + 2 * i]);
}

inline Node Node::Value(std::size_t i) const {
  if (!IsMap() || 2 * i >= Data().b()) return {};
  return Node(doc_, doc_->kids_[Data().a + 2 * i + 1]);
}

/// What a reader reports besides the tree.
struct ReadReport {
  bool second_document = false;       ///< the stream holds another document after the first
  std::size_t second_document_pos = 0;
  bool has_alias = false;  ///< some node is shared: the limits are checked over the expansion
};

/// Reads `text` (checked to be UTF-8 already) into `doc`: JSON when its
/// first non-blank character is `{` and it parses as JSON, YAML otherwise.
/// Syntax errors, and trees beyond `limits`, are reported to `diag` and
/// raise Abort.
void ReadDocument(std::string_view text, const LoadLimits& limits, Diagnostics& diag, Document& doc,
                  ReadReport& report);

/// The YAML reader (libfyaml). Returns false after reporting a syntax error.
bool ReadYaml(std::string_view text, const LoadLimits& limits, Diagnostics& diag, Document& doc,
              ReadReport& report);
/// The JSON reader (simdjson). Returns false, reporting nothing, when the
/// text is not JSON (the YAML reader then reads it and names the problem).
bool ReadJson(std::string_view text, const LoadLimits& limits, Document& doc);

}  // namespace tenon::loader
