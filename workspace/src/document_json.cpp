// Reading a JSON workspace into the located document tree with simdjson's
// On-Demand API (simdjson 3.0, https://simdjson.github.io/simdjson/ :
// raw_json_token() points into the input, which gives every node its place).
// A file that is not JSON is left to the YAML reader (YAML 1.2 contains
// JSON), which reads it or names what is wrong with it.

#include <simdjson.h>

#include <string>
#include <vector>

#include "document.hpp"

namespace tenon::loader {

namespace {

namespace od = simdjson::ondemand;

class JsonReader {
 public:
  JsonReader(std::string_view text, const simdjson::padded_string& padded, const LoadLimits& limits, Document& doc)
      : text_(text), base_(padded.data()), limits_(limits), doc_(doc) {}

  /// The node of `value`; false when the text is not JSON or passes a limit.
  bool Read(od::value value, int depth, std::uint32_t& out) {
    if (++nodes_ > limits_.max_nodes || depth > limits_.max_depth) return false;
    const std::string_view token = value.raw_json_token();
    const std::size_t pos = Offset(token.data());
    od::json_type type;
    if (value.type().get(type)) return false;
    switch (type) {
      case od::json_type::object: {
        od::object object;
        if (value.get_object().get(object)) return false;
        std::vector<std::uint32_t> kids;
        for (auto field_result : object) {
          od::field field;
          if (std::move(field_result).get(field)) return false;
          if (++nodes_ > limits_.max_nodes || depth + 1 > limits_.max_depth) return false;
          const char* raw = field.key().raw();
          std::string_view key;
          if (field.unescaped_key().get(key)) return false;
          kids.push_back(doc_.AddScalar(Offset(raw) - 1, InInput(raw, key), true));
          std::uint32_t v;
          if (!Read(field.value(), depth + 1, v)) return false;
          kids.push_back(v);
        }
        out = doc_.AddCollection(NodeData::kMap, pos, kids.data(), kids.size());
        return true;
      }
      case od::json_type::array: {
        od::array array;
        if (value.get_array().get(array)) return false;
        std::vector<std::uint32_t> kids;
        for (auto element : array) {
          od::value v;
          if (std::move(element).get(v)) return false;
          std::uint32_t node;
          if (!Read(v, depth + 1, node)) return false;
          kids.push_back(node);
        }
        out = doc_.AddCollection(NodeData::kSequence, pos, kids.data(), kids.size());
        return true;
      }
      case od::json_type::string: {
        std::string_view s;
        if (value.get_string().get(s)) return false;
        out = doc_.AddScalar(pos, InInput(token.data() + 1, s), true);
        return true;
      }
      case od::json_type::number: {
        // The number's own spelling: the model builder parses and echoes it.
        const auto number = value.get_double();
        if (number.error() && number.error() != simdjson::NUMBER_OUT_OF_RANGE) return false;
        out = doc_.AddScalar(pos, text_.substr(pos, Trimmed(token).size()), false);
        return true;
      }
      case od::json_type::boolean: {
        bool b;
        if (value.get_bool().get(b)) return false;
        out = doc_.AddScalar(pos, text_.substr(pos, b ? 4 : 5), false);
        return true;
      }
      case od::json_type::null: {
        bool is_null = false;  // the error-code form: the bool conversion throws
        if (value.is_null().get(is_null) || !is_null) return false;
        out = doc_.AddNull(pos);
        return true;
      }
    }
    return false;
  }

 private:
  std::size_t Offset(const char* p) const { return static_cast<std::size_t>(p - base_); }
  /// `s` as a view of the input when the input spells it unescaped at `raw`
  /// (no copy), else `s` itself (copied into the document).
  std::string_view InInput(const char* raw, std::string_view s) const {
    const std::size_t at = Offset(raw);
    if (at + s.size() < text_.size() && text_.compare(at, s.size(), s) == 0 && text_[at + s.size()] == '"')
      return text_.substr(at, s.size());
    return s;
  }
  static std::string_view Trimmed(std::string_view token) {
    while (!token.empty() && (token.back() == ' ' || token.back() == '\t' || token.back() == '\n' ||
                              token.back() == '\r'))
      token.remove_suffix(1);
    return token;
  }

  std::string_view text_;
  const char* base_;
  const LoadLimits& limits_;
  Document& doc_;
  std::size_t nodes_ = 0;
};

}  // namespace

bool ReadJson(std::string_view text, const LoadLimits& limits, Document& doc) try {
  const simdjson::padded_string padded(text.data(), text.size());
  od::parser parser;
  od::document json;
  if (parser.iterate(padded).get(json)) return false;
  od::value root;
  if (json.get_value().get(root)) return false;
  JsonReader reader(text, padded, limits, doc);
  std::uint32_t node;
  if (!reader.Read(root, 0, node)) return false;
  // Trailing text: let the YAML reader name it.
  if (json.current_location().error() != simdjson::OUT_OF_BOUNDS) return false;
  doc.SetRoot(node);
  return true;
} catch (const simdjson::simdjson_error&) {
  // No simdjson exception crosses the reader: a value of an unexpected
  // type is text the YAML reader then names.
  return false;
}

}  // namespace tenon::loader
