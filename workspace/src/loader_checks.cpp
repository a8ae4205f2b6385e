// Checks beyond the shape of the tree: the bytes of the file, and the
// warnings of legal but suspicious input.

#include "loader_internal.hpp"

namespace tenon::loader {

void CheckBytes(std::string_view text, Diagnostics& diag) {
  // Binary garbage and invalid UTF-8 are reported at their place before the
  // YAML parser sees them.
  int line = 1, column = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t len = 1;
    bool ok = true;
    if (c == 0) {
      ok = false;
    } else if (c < 0x80) {
      ok = (c >= 0x20 && c != 0x7f) || c == '\n' || c == '\r' || c == '\t';
    } else if ((c & 0xE0) == 0xC0) {
      len = 2;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
    } else {
      ok = false;
    }
    if (ok && len > 1) {
      if (i + len > text.size()) ok = false;
      for (std::size_t k = 1; ok && k < len; ++k)
        ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    }
    if (!ok) {
      diag.Error(diag.Loc(line, column), "the file is not UTF-8 text (byte 0x" +
                                   std::string(1, "0123456789abcdef"[c >> 4]) +
                                   std::string(1, "0123456789abcdef"[c & 15]) + ")");
      throw Abort{};
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
}

void WarnSuspicious(const Workspace& ws, Values& values) {
  (void)ws;
  (void)values;
}

}  // namespace tenon::loader
