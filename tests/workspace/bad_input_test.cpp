// The corpus of malformed workspace files in tests/data/bad: every file must be
// rejected with tenon::InvalidInput, and the message must say where (the file,
// and the line for everything but whole-file problems) and what is wrong.
//
// Each corpus file starts with a comment `# expect: TEXT`, TEXT being part of
// the expected message. Files that cannot carry that line (empty, binary) have
// their expectation in kExpectedHere below.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/workspace/loader.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kCorpusDir = TENON_SOURCE_DIR "/tests/data/bad";

/// Expectations of the files that cannot start with an `# expect:` line.
const std::map<std::string, std::string> kExpectedHere = {
    {"001-empty-file.yaml", "the file is empty"},
    {"003-binary-garbage.yaml", "the file is not UTF-8 text"},
    // JSON alone, read by the JSON reader (a comment line would make them YAML).
    {"114-json-only-string-for-number.json", "found the quoted string \"4\""},
    {"115-json-only-duplicate-key.json", "duplicate key `size` (first given on line 2)"},
    {"116-json-only-unclosed-brace.json", "not valid JSON (nor YAML): the file ends before the `{` opened here is closed"},
    {"117-json-only-deep-nesting.json", "nesting deeper than 64 levels"},
    {"118-json-only-huge-number.json", "must be a finite number, found 1e400"},
};

/// Problems with the whole file, which have no line to point at.
const std::set<std::string> kWholeFile = {
    "001-empty-file.yaml",
    "002-only-comment.yaml",
    "003-binary-garbage.yaml",
};

std::vector<fs::path> CorpusFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kCorpusDir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// The text after `# expect: ` on the first line, or "" when there is none.
std::string ExpectLine(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string prefix = "# expect: ";
  if (line.rfind(prefix, 0) != 0) return "";
  return line.substr(prefix.size());
}

/// A file in the temporary directory, removed when the guard goes.
struct TempFile {
  fs::path path;
  explicit TempFile(const std::string& stem) {
    std::random_device rd;
    path = fs::temp_directory_path() /
           (stem + "-" + std::to_string(rd()) + "-" + std::to_string(rd()) + ".yaml");
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

TEST(BadInput, EveryCorpusFileIsRejectedWithALocatedMessage) {
  const std::vector<fs::path> files = CorpusFiles();
  ASSERT_GE(files.size(), 40u) << "the corpus in " << kCorpusDir << " is too small";

  std::set<std::string> seen;
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    const std::string path = file.string();
    seen.insert(name);
    SCOPED_TRACE(name);

    std::string expected = ExpectLine(file);
    if (auto it = kExpectedHere.find(name); it != kExpectedHere.end()) {
      EXPECT_TRUE(expected.empty()) << "expectation given both in the file and in the test";
      expected = it->second;
    }
    if (expected.empty()) {
      ADD_FAILURE() << name << ": no `# expect: ` first line and no expectation in the test";
      continue;
    }

    try {
      tenon::LoadWorkspace(path);
      ADD_FAILURE() << name << " was accepted; it should be rejected with \"" << expected << "\"";
      continue;
    } catch (const tenon::InvalidInput& e) {
      const std::string what = e.what();
      const auto& diagnostics = e.diagnostics();
      ASSERT_FALSE(diagnostics.empty()) << name << ": InvalidInput without diagnostics";
      EXPECT_NE(what.find(expected), std::string::npos)
          << name << ": expected the message to contain \"" << expected << "\", got:\n" << what;
      EXPECT_TRUE(StartsWith(what, "error: " + path + ":"))
          << name << ": the message does not start with `error: " << path << ":`, got:\n" << what;

      // Every diagnostic names this file.
      for (const tenon::Diagnostic& d : diagnostics) {
        EXPECT_EQ(d.location.file, path) << name << ": " << d.Format();
        EXPECT_TRUE(StartsWith(d.Format(), "error: " + path + ":")) << d.Format();
        EXPECT_FALSE(d.message.empty()) << name << ": a diagnostic without a message";
      }

      // The diagnostic that says what is wrong also says where.
      const auto match = std::find_if(diagnostics.begin(), diagnostics.end(),
                                      [&](const tenon::Diagnostic& d) {
                                        return d.message.find(expected) != std::string::npos;
                                      });
      if (match == diagnostics.end()) {
        ADD_FAILURE() << name << ": no single diagnostic contains \"" << expected << "\"";
        continue;
      }
      if (!kWholeFile.count(name)) {
        EXPECT_GT(match->location.line, 0) << name << ": no line in " << match->Format();
        EXPECT_GT(match->location.column, 0) << name << ": no column in " << match->Format();
        EXPECT_TRUE(StartsWith(match->Format(), "error: " + path + ":" +
                                                    std::to_string(match->location.line) + ":"))
            << match->Format();
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": threw something other than InvalidInput: " << e.what();
    } catch (...) {
      ADD_FAILURE() << name << ": threw something other than a std::exception";
    }
  }
  // The exceptions named in this test must exist in the corpus.
  for (const auto& [name, text] : kExpectedHere)
    EXPECT_TRUE(seen.count(name)) << name << " is missing from the corpus";
  for (const std::string& name : kWholeFile)
    EXPECT_TRUE(seen.count(name)) << name << " is missing from the corpus";
}

TEST(BadInput, BinaryCorpusFileIsReallyBinary) {
  // The binary case is only meaningful if the committed file holds a NUL byte.
  std::ifstream in(kCorpusDir + "/003-binary-garbage.yaml", std::ios::binary);
  ASSERT_TRUE(in) << "003-binary-garbage.yaml is missing";
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find('\0'), std::string::npos);
}

TEST(BadInput, FiftyMegabyteFileIsRejected) {
  TempFile big("tenon-bad-input-50mb");
  {
    std::ofstream out(big.path, std::ios::binary);
    ASSERT_TRUE(out) << "cannot create " << big.path;
    out << "tenon: 1\nobjects: {}\n";
    const std::string line = "# " + std::string(1021, 'x') + "\n";  // 1 KiB
    for (int i = 0; i < 50 * 1024; ++i) out << line;
    ASSERT_TRUE(out.good()) << "cannot write " << big.path;
  }
  ASSERT_GE(fs::file_size(big.path), 50u << 20);

  const std::string path = big.path.string();
  try {
    tenon::LoadWorkspace(path);
    ADD_FAILURE() << "a 50 MB file was accepted";
  } catch (const tenon::InvalidInput& e) {
    const std::string what = e.what();
    ASSERT_EQ(e.diagnostics().size(), 1u) << what;
    EXPECT_NE(what.find("file too large"), std::string::npos) << what;
    EXPECT_TRUE(StartsWith(what, "error: " + path + ": file too large")) << what;
    EXPECT_EQ(e.diagnostics()[0].location.file, path);
    EXPECT_EQ(e.diagnostics()[0].location.line, 0);
  }
  fs::remove(big.path);
  EXPECT_FALSE(fs::exists(big.path));
}

TEST(BadInput, AllProblemsReportedTogether) {
  TempFile file("tenon-bad-input-three");
  {
    std::ofstream out(file.path, std::ios::binary);
    ASSERT_TRUE(out) << "cannot create " << file.path;
    out << "tenon: 1\n"
           "tolerances: {nearly_equal: 2}\n"       // line 2: out of range
           "objects:\n"
           "  block:\n"
           "    size: [4, 2, 1]\n"
           "    features:\n"
           "      top:\n"
           "        type: rectangular-face\n"
           "        length: 4\n"
           "        width: .nan\n"                  // line 10: not finite
           "        center: [0, 0, 0.5]\n"
           "        normal: h-axis\n"
           "  peg:\n"
           "    size: [2, 0.5, 0.5]\n"
           "    features:\n"
           "      end: {type: circular-face, diameter: 0.5, center: [-1, 0, 0], normal: neg-l-axis}\n"
           "tasks:\n"
           "  - fit pin into block\n";             // line 18: no such object
  }
  const std::string path = file.path.string();
  try {
    tenon::LoadWorkspace(path);
    ADD_FAILURE() << "a file with three errors was accepted";
  } catch (const tenon::InvalidInput& e) {
    const auto& d = e.diagnostics();
    ASSERT_EQ(d.size(), 3u) << e.what();
    const std::vector<std::pair<int, std::string>> expected = {
        {2, "tolerances.nearly_equal: must lie in [0, 1)"},
        {10, "feature block.top.width: must be a finite number"},
        {18, "no object named `pin`"},
    };
    for (const auto& [line, text] : expected) {
      const auto it = std::find_if(d.begin(), d.end(), [&](const tenon::Diagnostic& x) {
        return x.message.find(text) != std::string::npos;
      });
      ASSERT_NE(it, d.end()) << "no diagnostic says \"" << text << "\":\n" << e.what();
      EXPECT_EQ(it->location.file, path);
      EXPECT_EQ(it->location.line, line) << it->Format();
    }
    // what() lists all three, one per line.
    const std::string what = e.what();
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 2) << what;
  }
}

/// The diagnostics of a corpus file.
std::vector<tenon::Diagnostic> Diagnose(const std::string& name) {
  try {
    tenon::LoadWorkspace(kCorpusDir + "/" + name);
  } catch (const tenon::InvalidInput& e) {
    return e.diagnostics();
  }
  return {};
}

TEST(BadInput, OneBadDimensionIsOneError) {
  // The rejected feature is not reported again as unknown by `inclusive`.
  const auto d = Diagnose("111-one-bad-dimension-one-error.yaml");
  ASSERT_EQ(d.size(), 1u) << (d.empty() ? "" : d.back().Format());
  EXPECT_EQ(d[0].location.line, 16);
}

TEST(BadInput, RejectedTaskGivesNoOrderErrors) {
  const auto d = Diagnose("112-rejected-task-no-order-errors.yaml");
  ASSERT_EQ(d.size(), 1u) << (d.size() > 1 ? d[1].Format() : "");
  EXPECT_NE(d[0].message.find("no object named `pin`"), std::string::npos);
}

TEST(BadInput, SyntaxErrorsSayWhatIsWrong) {
  const auto quote = Diagnose("108-unterminated-quote.yaml");
  ASSERT_EQ(quote.size(), 1u);
  EXPECT_NE(quote[0].message.find("unterminated quote"), std::string::npos) << quote[0].Format();
  EXPECT_EQ(quote[0].location.line, 5);
  EXPECT_EQ(quote[0].location.column, 12);  // the opening quote
  const auto tab = Diagnose("109-tab-indentation.yaml");
  ASSERT_EQ(tab.size(), 1u);
  EXPECT_NE(tab[0].message.find("a tab indents this line"), std::string::npos) << tab[0].Format();
  // libfyaml's "missing comma in flow sequence", in our words: what is
  // missing, and where the unclosed bracket was opened.
  const auto bracket = Diagnose("008-unclosed-bracket.yaml");
  ASSERT_EQ(bracket.size(), 1u);
  EXPECT_EQ(bracket[0].message,
            "not valid YAML: a `,` between two items, or the `]` that ends the sequence opened by `[` at 5:11, is "
            "missing before this")
      << bracket[0].Format();
  EXPECT_EQ(bracket[0].location.line, 7);
  EXPECT_EQ(bracket[0].location.column, 10);
  const auto name = Diagnose("110-ten-thousand-character-name.yaml");
  ASSERT_EQ(name.size(), 1u);
  EXPECT_NE(name[0].message.find("a name of 10001 characters"), std::string::npos) << name[0].Format();
  // Three different problems, three different messages.
  EXPECT_NE(quote[0].message, tab[0].message);
  EXPECT_NE(tab[0].message, name[0].message);
}

TEST(BadInput, NonAsciiIsPrintedAsWritten) {
  const auto d = Diagnose("113-non-ascii-name.yaml");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("\"caf\xc3\xa9\" is not a name"), std::string::npos) << d[0].Format();
}

TEST(BadInput, JsonErrorsAreLocatedLikeYaml) {
  // The same mistake in YAML and in JSON is the same message, each at its place.
  const std::string yaml =
      "tenon: 1\nobjects:\n  block:\n    size: [4, 2, 1]\n    features:\n      top: {type: circular-face, "
      "diameter: \"2\"}\n";
  const std::string json =
      "{\"tenon\": 1, \"objects\": {\"block\": {\"size\": [4, 2, 1],\n \"features\": {\"top\": "
      "{\"type\": \"circular-face\", \"diameter\": \"2\"}}}}}";
  std::vector<tenon::Diagnostic> from_yaml, from_json;
  try {
    tenon::ParseWorkspace(yaml, "a.yaml");
  } catch (const tenon::InvalidInput& e) {
    from_yaml = e.diagnostics();
  }
  try {
    tenon::ParseWorkspace(json, "a.json");
  } catch (const tenon::InvalidInput& e) {
    from_json = e.diagnostics();
  }
  ASSERT_EQ(from_yaml.size(), 1u);
  ASSERT_EQ(from_json.size(), 1u);
  EXPECT_EQ(from_yaml[0].message, from_json[0].message);
  EXPECT_EQ(from_yaml[0].location.line, 6);
  EXPECT_EQ(from_yaml[0].location.column, 44);  // the opening quote of "2"
  EXPECT_EQ(from_json[0].location.line, 2);
  EXPECT_EQ(from_json[0].location.column, 60);
}

TEST(BadInput, ALoadedFileIsLocatedAsItsTextIs) {
  // LoadWorkspace frees the file's text once the tree is read (an ASCII
  // file's tree keeps copies of its scalars and counts columns from the line
  // starts alone); ParseWorkspace reads a text its caller keeps. Every
  // corpus file must give the same messages at the same places both ways.
  auto diagnose = [](auto&& load) {
    std::vector<std::string> out;
    try {
      load();
    } catch (const tenon::InvalidInput& e) {
      for (const tenon::Diagnostic& d : e.diagnostics()) out.push_back(d.Format());
    }
    return out;
  };
  std::size_t located = 0;
  for (const fs::path& file : CorpusFiles()) {
    SCOPED_TRACE(file.filename().string());
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto loaded = diagnose([&] { tenon::LoadWorkspace(file.string()); });
    const auto parsed = diagnose([&] { tenon::ParseWorkspace(text, file.string(), file.parent_path().string()); });
    EXPECT_EQ(loaded, parsed);
    for (const std::string& d : loaded) located += d.find(".yaml:0:0") == std::string::npos;
  }
  EXPECT_GT(located, 40u) << "most corpus messages have a line and a column";
  // A good file's warnings, located the same way (a feature outside its part's box).
  TempFile file("warned");
  const std::string text =
      "tenon: 1\nobjects:\n  peg:\n    size: [2, 1, 1]\n    features:\n      tip: {type: circular-face, "
      "diameter: 1, center: [0, 0, 5], normal: [0, 0, 1]}\n";
  std::ofstream(file.path, std::ios::binary) << text;
  const auto loaded = tenon::LoadWorkspaceWithWarnings(file.path.string());
  const auto parsed = tenon::ParseWorkspaceWithWarnings(text, file.path.string(), file.path.parent_path().string());
  ASSERT_FALSE(loaded.warnings.empty());
  ASSERT_EQ(loaded.warnings.size(), parsed.warnings.size());
  for (std::size_t i = 0; i < loaded.warnings.size(); ++i) {
    EXPECT_EQ(loaded.warnings[i].Format(), parsed.warnings[i].Format());
    EXPECT_EQ(loaded.warnings[i].location.line, 6);
  }
}
