// Reading YAML into the located document tree with libfyaml's event parser
// (libfyaml 0.7, https://github.com/pantoniou/libfyaml: fy_parser_parse
// yields one event at a time, each with its marks; no document tree of the
// library's own is built). The tree is built bottom-up: a collection's node
// is added when it ends, after its kids.

#include <libfyaml.h>

#include <map>
#include <memory>
#include <tuple>
#include <string>

#include "document.hpp"

namespace tenon::loader {

namespace {

struct ParserDeleter {
  void operator()(fy_parser* p) const { fy_parser_destroy(p); }
};
struct DiagDeleter {
  void operator()(fy_diag* d) const { fy_diag_destroy(d); }
};
struct EventGuard {
  fy_parser* parser;
  fy_event* event;
  ~EventGuard() { fy_parser_event_free(parser, event); }
};

std::string_view TokenText(fy_token* token) {
  if (!token) return {};
  std::size_t len = 0;
  const char* text = fy_token_get_text(token, &len);
  return text ? std::string_view(text, len) : std::string_view();
}

/// YAML 1.2's core schema null: an empty plain scalar, `~` and `null`.
bool IsNullWord(std::string_view s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

std::size_t StartPos(fy_event* event) {
  const fy_mark* mark = fy_event_start_mark(event);
  return mark ? mark->input_pos : 0;
}

/// Where a node begins: at its anchor or tag when it has one, at the
/// opening quote of a quoted scalar (where the old reader, yaml-cpp, put
/// it too).
std::size_t NodePos(fy_event* event, fy_token* anchor, fy_token* tag, std::string_view text) {
  std::size_t pos = StartPos(event);
  if (event->type == FYET_SCALAR) {
    const fy_scalar_style style = fy_token_scalar_style(event->scalar.value);
    const char quote = style == FYSS_SINGLE_QUOTED ? '\'' : style == FYSS_DOUBLE_QUOTED ? '"' : 0;
    if (quote && pos > 0 && pos <= text.size() && text[pos - 1] == quote) --pos;
  }
  for (fy_token* token : {anchor, tag}) {
    if (!token) continue;
    const fy_mark* mark = fy_token_start_mark(token);
    if (!mark || mark->input_pos >= pos) continue;
    pos = mark->input_pos;
    if (token == anchor && pos > 0 && text[pos - 1] == '&') --pos;  // the anchor's text leaves out its `&`
  }
  return pos;
}

struct Frame {
  NodeData::Kind kind;
  std::size_t pos;
  std::string anchor;
  std::vector<std::uint32_t> kids;
};

}  // namespace

bool ReadYaml(std::string_view text, const LoadLimits& limits, Diagnostics& diag, Document& doc,
              ReadReport& report) {
  fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = nullptr;
  dcfg.colorize = false;
  std::unique_ptr<fy_diag, DiagDeleter> fdiag(fy_diag_create(&dcfg));
  if (fdiag) fy_diag_set_collect_errors(fdiag.get(), true);

  fy_parse_cfg cfg{};
  cfg.flags = static_cast<fy_parse_cfg_flags>(FYPCF_QUIET | FYPCF_COLLECT_DIAG | FYPCF_DISABLE_DEPTH_LIMIT |
                                              FYPCF_JSON_NONE);
  cfg.diag = fdiag.get();
  std::unique_ptr<fy_parser, ParserDeleter> parser(fy_parser_create(&cfg));
  if (!parser || fy_parser_set_string(parser.get(), text.data(), text.size()) != 0) {
    diag.Error(diag.Loc(0, 0), "not valid YAML: the parser could not be started");
    return false;
  }

  std::vector<Frame> stack;  // the open collections; frames above `depth` are kept for reuse
  std::size_t depth = 0;
  std::map<std::string, std::uint32_t, std::less<>> anchors;
  std::size_t documents = 0;
  std::size_t nodes = 0;
  bool done = false;

  // Every node is counted and its depth checked as it starts, in document
  // order: the order of the model builder's reading.
  auto check_node = [&](std::size_t pos) {
    if (++nodes > limits.max_nodes) {
      const auto [line, column] = doc.LineColumn(pos);
      diag.Error(diag.Loc(line, column), "the document expands to more than " + std::to_string(limits.max_nodes) +
                                             " nodes (aliases counted each time they are used)");
      throw Abort{};
    }
    if (depth > static_cast<std::size_t>(limits.max_depth)) {
      const auto [line, column] = doc.LineColumn(pos);
      diag.Error(diag.Loc(line, column), "nesting deeper than " + std::to_string(limits.max_depth) + " levels");
      throw Abort{};
    }
  };
  auto add = [&](std::uint32_t node) {
    if (depth == 0) {
      doc.SetRoot(node);
    } else {
      stack[depth - 1].kids.push_back(node);
    }
  };
  auto open = [&](NodeData::Kind kind, std::size_t pos, fy_token* anchor) {
    check_node(pos);
    if (stack.size() <= depth) stack.emplace_back();
    Frame& f = stack[depth++];
    f.kind = kind;
    f.pos = pos;
    f.anchor = std::string(TokenText(anchor));
    f.kids.clear();
  };
  auto close = [&] {
    Frame& f = stack[--depth];
    const std::uint32_t node = doc.AddCollection(f.kind, f.pos, f.kids.data(), f.kids.size());
    if (!f.anchor.empty()) anchors[f.anchor] = node;
    add(node);
  };

  while (!done) {
    fy_event* event = fy_parser_parse(parser.get());
    if (!event) break;
    EventGuard guard{parser.get(), event};
    switch (event->type) {
      case FYET_DOCUMENT_START:
        if (++documents > 1) {
          // Only the first document is read; the caller warns of the rest.
          report.second_document = true;
          report.second_document_pos = StartPos(event);
          done = true;
        }
        break;
      case FYET_MAPPING_START:
        open(NodeData::kMap, NodePos(event, event->mapping_start.anchor, event->mapping_start.tag, text),
             event->mapping_start.anchor);
        break;
      case FYET_SEQUENCE_START:
        open(NodeData::kSequence, NodePos(event, event->sequence_start.anchor, event->sequence_start.tag, text),
             event->sequence_start.anchor);
        break;
      case FYET_MAPPING_END:
      case FYET_SEQUENCE_END:
        close();
        break;
      case FYET_SCALAR: {
        const std::size_t pos = NodePos(event, event->scalar.anchor, event->scalar.tag, text);
        check_node(pos);
        const std::string_view value = TokenText(event->scalar.value);
        const fy_scalar_style style = fy_token_scalar_style(event->scalar.value);
        std::uint32_t node;
        if (style == FYSS_PLAIN && IsNullWord(value))
          node = doc.AddNull(pos);
        else
          node = doc.AddScalar(pos, value, style != FYSS_PLAIN);
        if (event->scalar.anchor) anchors[std::string(TokenText(event->scalar.anchor))] = node;
        add(node);
        break;
      }
      case FYET_ALIAS: {
        const std::string_view name = TokenText(event->alias.anchor);
        const auto it = anchors.find(name);
        if (it == anchors.end()) {
          const auto [line, column] = doc.LineColumn(StartPos(event));
          diag.Error(diag.Loc(line, column),
                     "not valid YAML: the alias `*" + std::string(name).substr(0, 60) +
                         "` names no anchor defined before it");
          return false;
        }
        report.has_alias = true;
        add(it->second);
        break;
      }
      default:
        break;
    }
  }
  if (!done && fy_parser_get_stream_error(parser.get())) {
    int line = 0, column = 0;
    std::string message = "the parser stopped";
    if (fdiag) {
      void* iter = nullptr;
      if (fy_diag_error* e = fy_diag_errors_iterate(fdiag.get(), &iter)) {
        line = e->line;  // libfyaml's collected errors count from 1
        column = e->column;
        if (e->msg) message = e->msg;
        // A quoted string the parser ran on past its line is, far more
        // often than not, a missing closing quote: say so, at the quote.
        const fy_mark* mark = e->fyt ? fy_token_start_mark(e->fyt) : nullptr;
        if (mark && message.find("quoted scalar") != std::string::npos) {
          std::size_t pos = mark->input_pos;
          if (pos < text.size() && text[pos] != '"' && text[pos] != '\'' && pos > 0) --pos;
          if (pos < text.size() && (text[pos] == '"' || text[pos] == '\'')) {
            const char quote = text[pos];
            bool closed = false;
            for (std::size_t i = pos + 1; i < text.size() && text[i] != '\n'; ++i) {
              if (quote == '"' && text[i] == '\\') {
                ++i;
              } else if (text[i] == quote) {
                if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
                  ++i;
                } else {
                  closed = true;
                  break;
                }
              }
            }
            if (!closed) {
              std::tie(line, column) = doc.LineColumn(pos);
              message = std::string("unterminated quote: the string opened by ") + quote +
                        " here is not closed on its line (" + message + ")";
            }
          }
        }
      }
    }
    // Run out of text inside a flow collection: name the bracket not closed.
    const std::size_t last = text.find_last_not_of(" \t\r\n");
    if (depth > 0 && last != std::string_view::npos && message.find("quote") == std::string::npos) {
      const auto [end_line, end_column] = doc.LineColumn(last);
      const Frame& open_frame = stack[depth - 1];
      const std::size_t at = open_frame.pos;
      if ((line > end_line || (line == end_line && column > end_column)) && at < text.size() &&
          (text[at] == '{' || text[at] == '[')) {
        std::tie(line, column) = doc.LineColumn(at);
        message = std::string("the file ends before the `") + text[at] + "` opened here is closed (" + message + ")";
      }
    }
    // Two more of libfyaml's messages in our words, at its location.
    const bool in_sequence = message.rfind("missing comma in flow sequence", 0) == 0;
    const bool in_mapping = message.rfind("missing comma in flow mapping", 0) == 0;
    if (in_sequence || in_mapping) {
      const char open_bracket = in_sequence ? '[' : '{', close_bracket = in_sequence ? ']' : '}';
      message = std::string("a `,` between two items, or the `") + close_bracket + "` that ends the " +
                (in_sequence ? "sequence" : "mapping");
      for (std::size_t i = depth; i-- > 0;) {
        const std::size_t at = stack[i].pos;
        if (at < text.size() && text[at] == open_bracket) {
          const auto [open_line, open_column] = doc.LineColumn(at);
          message += std::string(" opened by `") + open_bracket + "` at " + std::to_string(open_line) + ":" +
                     std::to_string(open_column);
          break;
        }
      }
      message += ", is missing before this";
    } else if (message.find("tab character") != std::string::npos && message.find("indentation") != std::string::npos) {
      message = "a tab indents this line: YAML indents with spaces only";
    }
    diag.Error(diag.Loc(line, column), "not valid YAML: " + message);
    return false;
  }
  if (depth != 0) {
    diag.Error(diag.Loc(0, 0), "not valid YAML: the document ends inside a collection");
    return false;
  }
  return true;
}

}  // namespace tenon::loader
