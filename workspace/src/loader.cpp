// Reading workspace files: the public entry points. The jobs are in their
// own files (loader_internal.hpp).

#include "tenon/workspace/loader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "loader_internal.hpp"

namespace tenon {

namespace fs = std::filesystem;

namespace {

/// Reads `text` into a workspace. `owned`, when given, holds `text`: it is
/// freed once the tree is read (the tree keeps copies of its scalars), so
/// that the text, the tree and the model are not all held at once.
LoadResult Parse(std::string_view text, std::string* owned, const std::string& file, const std::string& base_dir,
                 const LoadLimits& limits) {
  loader::Diagnostics diag(file);
  loader::Values values(diag);
  LoadResult result;
  result.workspace.file = file;
  try {
    const std::size_t max_bytes = std::min(limits.max_bytes, loader::Document::kMaxInput);
    if (text.size() > max_bytes) {
      diag.Error(diag.Loc(0, 0), "file too large: " + std::to_string(text.size()) + " bytes (the limit is " +
                                     std::to_string(max_bytes) + ")");
      throw loader::Abort{};
    }
    loader::CheckBytes(text, diag);
    loader::Document doc(text);
    loader::ReadReport report;
    loader::ReadDocument(text, limits, diag, doc, report);
    if (owned && doc.Ascii()) {
      doc.ReleaseInput();
      std::string().swap(*owned);
    }
    if (report.second_document) {
      const auto [line, column] = doc.LineColumn(report.second_document_pos);
      diag.Warn(diag.Loc(line, column), "a second YAML document begins here; it is ignored (only the first is read)");
    }
    loader::BuildModel(doc, base_dir, result.workspace, values);
    if (!diag.HasErrors()) loader::WarnSuspicious(result.workspace, values);
  } catch (const loader::Abort&) {
  }
  if (diag.HasErrors()) throw InvalidInput(std::move(diag.errors()));
  result.warnings = std::move(diag.warnings());
  return result;
}

}  // namespace

LoadResult ParseWorkspaceWithWarnings(std::string_view text, const std::string& file, const std::string& base_dir,
                                      const LoadLimits& limits) {
  return Parse(text, nullptr, file, base_dir, limits);
}

Workspace ParseWorkspace(std::string_view text, const std::string& file, const std::string& base_dir,
                         const LoadLimits& limits) {
  return ParseWorkspaceWithWarnings(text, file, base_dir, limits).workspace;
}

LoadResult LoadWorkspaceWithWarnings(const std::string& path, const LoadLimits& limits) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InvalidInput(SourceLocation{path, 0, 0}, "cannot read the file (no such file, or not a regular file)");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InvalidInput(SourceLocation{path, 0, 0}, "cannot read the file: " + ec.message());
  if (size > limits.max_bytes)
    throw InvalidInput(SourceLocation{path, 0, 0},
                       "file too large: " + std::to_string(size) + " bytes (the limit is " +
                           std::to_string(limits.max_bytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(SourceLocation{path, 0, 0}, "cannot open the file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  const std::string base = fs::path(path).parent_path().string();
  return Parse(text, &text, path, base.empty() ? "." : base, limits);
}

Workspace LoadWorkspace(const std::string& path, const LoadLimits& limits) {
  return LoadWorkspaceWithWarnings(path, limits).workspace;
}

}  // namespace tenon
