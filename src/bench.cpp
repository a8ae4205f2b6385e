// `tenon bench SUITE.yaml [--jobs J] [-o results.jsonl]`: plan, access and
// commands (and solve, where a workspace has relations) over a suite's
// families, sizes and seeds (docs/cli.md). Each run is a forked process, up
// to J at once, so that one run's memory is measured alone (its peak
// resident set, from wait4) and a crash is that run's answer, not the
// bench's. One JSON line per run, in the suite's order whatever the order
// of completion: identical for the same suite except `time_ms` and
// `rss_kb`. A progress bar on stderr; a summary table; with -o, plots by
// `python3 -m tenon.plots` (matplotlib). `--list` prints the runs and
// `--run I [--count N]` runs N from I (the chunks that `python3 -m
// tenon.sweep` distributes).

#include <nlohmann/json.hpp>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "generate.hpp"
#include "scene.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::cli {

namespace {

using Json = nlohmann::ordered_json;

struct Run {
  std::string family;
  int size = 0;
  std::uint64_t seed = 0;
};

struct Suite {
  std::string name;
  std::vector<std::string> commands;  // plan, solve, access, commands
  std::vector<Run> runs;
};

SourceLocation At(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return SourceLocation{file, m.line + 1, m.column + 1};
}

/// Reads the suite; every problem is reported at once, located.
Suite ReadSuite(const std::string& file) {
  std::vector<Diagnostic> problems;
  YAML::Node root;
  try {
    std::ifstream in(file);
    if (!in) throw InvalidInput(SourceLocation{file, 0, 0}, "cannot read " + file);
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(SourceLocation{file, e.mark.line + 1, e.mark.column + 1}, "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InvalidInput(SourceLocation{file, 1, 1}, "a suite is a mapping with `runs`");
  Suite suite;
  const auto integer = [&](const YAML::Node& n, const std::string& what, long lo, long hi) -> std::optional<long> {
    try {
      const long v = n.as<long>();
      if (v < lo || v > hi) {
        problems.push_back({At(file, n), what + " " + n.as<std::string>() + ": must be " + std::to_string(lo) + " to " + std::to_string(hi)});
        return std::nullopt;
      }
      return v;
    } catch (const YAML::Exception&) {
      problems.push_back({At(file, n), what + ": expected a whole number"});
      return std::nullopt;
    }
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "suite" && key != "commands" && key != "runs")
      problems.push_back({At(file, kv.first), "unknown key `" + key + "` (expected suite, commands, runs)"});
  }
  suite.name = root["suite"] ? root["suite"].as<std::string>() : file;
  if (const YAML::Node c = root["commands"]) {
    if (!c.IsSequence()) problems.push_back({At(file, c), "commands: expected a list of plan, solve, access, commands"});
    else
      for (const YAML::Node& n : c) {
        const std::string v = n.as<std::string>();
        if (v != "plan" && v != "solve" && v != "access" && v != "commands")
          problems.push_back({At(file, n), "unknown command `" + v + "` (expected plan, solve, access, commands)"});
        else
          suite.commands.push_back(v);
      }
  } else {
    suite.commands = {"plan", "solve", "access", "commands"};
  }
  const YAML::Node runs = root["runs"];
  if (!runs || !runs.IsSequence() || runs.size() == 0) {
    problems.push_back({runs ? At(file, runs) : SourceLocation{file, 1, 1}, "runs: expected a list of {family, sizes, seeds}"});
    throw InvalidInput(problems);
  }
  const auto& families = GeneratorFamilies();
  for (const YAML::Node& entry : runs) {
    if (!entry.IsMap() || !entry["family"]) {
      problems.push_back({At(file, entry), "a run needs a family, sizes and seeds"});
      continue;
    }
    for (const auto& kv : entry) {
      const std::string key = kv.first.as<std::string>();
      if (key != "family" && key != "sizes" && key != "seeds")
        problems.push_back({At(file, kv.first), "unknown key `" + key + "` (expected family, sizes, seeds)"});
    }
    const std::string family = entry["family"].as<std::string>();
    if (std::find(families.begin(), families.end(), family) == families.end()) {
      std::string list;
      for (const auto& f : families) list += (list.empty() ? "" : ", ") + f;
      problems.push_back({At(file, entry["family"]), "unknown family `" + family + "` (expected one of " + list + ")"});
    }
    std::vector<int> sizes;
    if (const YAML::Node s = entry["sizes"]) {
      if (s.IsSequence()) {
        for (const YAML::Node& n : s)
          if (auto v = integer(n, "size", 1, 200)) sizes.push_back(static_cast<int>(*v));
      } else if (auto v = integer(s, "size", 1, 200)) {
        sizes.push_back(static_cast<int>(*v));
      }
    } else {
      sizes.push_back(3);
    }
    std::vector<std::uint64_t> seeds;
    const YAML::Node s = entry["seeds"];
    if (!s) {
      problems.push_back({At(file, entry), "a run needs seeds: a list, or {from: S, count: N}"});
    } else if (s.IsSequence()) {
      for (const YAML::Node& n : s)
        if (auto v = integer(n, "seed", 0, 1L << 62)) seeds.push_back(static_cast<std::uint64_t>(*v));
    } else if (s.IsMap() && s["from"] && s["count"]) {
      const auto from = integer(s["from"], "seeds.from", 0, 1L << 62);
      const auto count = integer(s["count"], "seeds.count", 1, 100000);
      if (from && count)
        for (long i = 0; i < *count; ++i) seeds.push_back(static_cast<std::uint64_t>(*from + i));
    } else {
      problems.push_back({At(file, s), "seeds: expected a list, or {from: S, count: N}"});
    }
    for (int size : sizes)
      for (std::uint64_t seed : seeds) suite.runs.push_back({family, size, seed});
  }
  if (!problems.empty()) throw InvalidInput(problems);
  return suite;
}

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

/// One run, in this process: its JSON line without the memory.
Json RunOne(const Suite& suite, std::size_t index, const Options& options) {
  const Run& run = suite.runs[index];
  const auto has = [&](const char* c) { return std::find(suite.commands.begin(), suite.commands.end(), c) != suite.commands.end(); };
  Json line = {{"index", index}, {"suite", suite.name}, {"family", run.family}, {"size", run.size}, {"seed", run.seed}};
  Json time = Json::object();
  auto t0 = std::chrono::steady_clock::now();
  const std::string text = GenerateWorkspace(run.family, run.seed, run.size);
  const Workspace ws = ParseWorkspace(text, run.family + "-" + std::to_string(run.seed) + ".yaml");
  time["load"] = Ms(t0);
  line["objects"] = ws.objects.size();
  line["tasks"] = ws.tasks.size();
  t0 = std::chrono::steady_clock::now();
  const assembly::GeometricModel model(ws);
  Options plan_options = options;
  plan_options.answers = "no";  // nobody is there to ask
  plan_options.verbose = false;
  const planner::PlanResult plan = RunPlanner(ws, plan_options, &model);
  time["plan"] = Ms(t0);
  line["status"] = planner::ToString(plan.status);
  line["sequence"] = plan.sequence.size();
  line["search_steps"] = plan.stats.steps;
  line["backtracks"] = plan.stats.backtracks;
  line["conflicts"] = plan.stats.conflicts;
  const bool planned = plan.status == planner::PlanStatus::kPlanned;
  if (has("solve")) {
    line["solve"] = nullptr;
    if (!ws.relations.empty()) line["solve"] = "unsupported";  // the families have no relations
  }
  if (has("access")) {
    // The last step's receiving feature, before that step: the plan says
    // it is reachable, the check measures what that costs.
    line["access"] = nullptr;
    if (planned && !plan.sequence.empty()) {
      t0 = std::chrono::steady_clock::now();
      assembly::AssemblyState state = model.Initial();
      for (std::size_t k = 0; k + 1 < plan.sequence.size(); ++k) {
        const int t = plan.sequence[k];
        model.Execute(state, t, plan.network.Goal(t).subgoals.front(),
                      plan.goals[static_cast<std::size_t>(t)].mating);
      }
      const auto& last = plan.goals[static_cast<std::size_t>(plan.sequence.back())];
      const geometry::AccessResult a = model.Check(state, last.mating.front().second);
      time["access"] = Ms(t0);
      line["access"] = a.status == geometry::AccessStatus::kAccessible ? "accessible"
                       : a.status == geometry::AccessStatus::kBlocked  ? "blocked"
                                                                       : "undecided";
    }
  }
  if (has("commands")) {
    line["commands"] = nullptr;
    if (planned) {
      t0 = std::chrono::steady_clock::now();
      const commands::Refinement r = commands::Refine(ws, plan);
      time["commands"] = Ms(t0);
      line["commands"] = r.ok ? "refined" : "failed";
    }
  }
  line["time_ms"] = time;
  return line;
}

void Progress(std::size_t done, std::size_t total, std::chrono::steady_clock::time_point start) {
  const double s = Ms(start) / 1000;
  const double rate = s > 0 ? static_cast<double>(done) / s : 0;
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar += std::string(static_cast<std::size_t>(width - filled), '.');
  char text[160];
  const double left = rate > 0 ? static_cast<double>(total - done) / rate : 0;
  std::snprintf(text, sizeof text, "\r[%s] %zu/%zu  %.1f runs/s  %.0f s left ", bar.c_str(), done, total, rate, left);
  std::cerr << text << std::flush;
}

/// Forks the runs, `jobs` at a time; the lines in the suite's order.
std::vector<std::string> RunAll(const Suite& suite, const std::vector<std::size_t>& indices, int jobs,
                                const Options& options, bool progress) {
  struct Child {
    pid_t pid;
    int fd;
    std::size_t index;
    std::string out;
  };
  std::vector<std::string> lines(indices.size());
  std::vector<Child> running;
  std::size_t next = 0, done = 0;  // positions in `indices`
  const auto start = std::chrono::steady_clock::now();
  std::cout.flush();
  std::cerr.flush();
  while (done < indices.size()) {
    while (next < indices.size() && static_cast<int>(running.size()) < jobs) {
      int fds[2];
      if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("fork failed");
      if (pid == 0) {
        close(fds[0]);
        std::string text;
        try {
          text = RunOne(suite, indices[next], options).dump();
        } catch (const std::exception& e) {
          text = Json{{"index", indices[next]}, {"error", e.what()}}.dump();
        }
        std::size_t at = 0;
        while (at < text.size()) {
          const ssize_t n = write(fds[1], text.data() + at, text.size() - at);
          if (n <= 0) break;
          at += static_cast<std::size_t>(n);
        }
        _exit(0);
      }
      close(fds[1]);
      running.push_back({pid, fds[0], next++, {}});
    }
    std::vector<pollfd> polls;
    for (const Child& c : running) polls.push_back({c.fd, POLLIN, 0});
    if (poll(polls.data(), polls.size(), -1) < 0) continue;
    for (std::size_t i = running.size(); i-- > 0;) {
      if (!(polls[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buffer[65536];
      const ssize_t n = read(running[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        running[i].out.append(buffer, static_cast<std::size_t>(n));
        continue;
      }
      // End of output: the run is over.
      close(running[i].fd);
      int status = 0;
      rusage usage{};
      wait4(running[i].pid, &status, 0, &usage);
      Json line;
      const std::size_t index = indices[running[i].index];
      const Run& run = suite.runs[index];
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !running[i].out.empty()) {
        line = Json::parse(running[i].out);
      } else {
        line = {{"index", index}, {"suite", suite.name}, {"family", run.family}, {"size", run.size},
                {"seed", run.seed}, {"status", "crashed"},
                {"signal", WIFSIGNALED(status) ? WTERMSIG(status) : 0}};
      }
      line["rss_kb"] = usage.ru_maxrss;
      lines[running[i].index] = line.dump();
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      ++done;
      if (progress) Progress(done, indices.size(), start);
    }
  }
  if (progress) std::cerr << "\n";
  return lines;
}

/// Per family and size: runs, planned, infeasible, undecided, failed, mean
/// plan time and conflicts.
std::string Summary(const std::vector<std::string>& lines) {
  struct Row {
    int runs = 0, planned = 0, infeasible = 0, undecided = 0, failed = 0;
    double time = 0, conflicts = 0;
  };
  std::map<std::pair<std::string, int>, Row> rows;
  for (const std::string& text : lines) {
    const Json line = Json::parse(text);
    Row& r = rows[{line.value("family", std::string("?")), line.value("size", 0)}];
    ++r.runs;
    const std::string status = line.value("status", std::string("failed"));
    if (status == "planned") ++r.planned;
    else if (status == "infeasible") ++r.infeasible;
    else if (status == "undecided") ++r.undecided;
    else ++r.failed;
    if (line.contains("time_ms") && line["time_ms"].contains("plan")) r.time += line["time_ms"]["plan"].get<double>();
    r.conflicts += line.value("conflicts", 0.0);
  }
  std::ostringstream os;
  char text[200];
  std::snprintf(text, sizeof text, "%-16s %5s %5s %8s %10s %10s %7s %12s %10s\n", "family", "size", "runs", "planned",
                "infeasible", "undecided", "failed", "plan ms", "conflicts");
  os << text;
  for (const auto& [key, r] : rows) {
    std::snprintf(text, sizeof text, "%-16s %5d %5d %8d %10d %10d %7d %12.2f %10.2f\n", key.first.c_str(), key.second,
                  r.runs, r.planned, r.infeasible, r.undecided, r.failed, r.time / r.runs, r.conflicts / r.runs);
    os << text;
  }
  return os.str();
}

/// The folder that holds the Python package `tenon` for the plots, looked
/// up as the package itself is installed (python/CMakeLists.txt): beside an
/// installed command, PREFIX/bin/tenon, it is PREFIX/TENON_PYTHON_INSTALL_DIR
/// (or that folder itself when it is absolute); else the build tree's
/// (TENON_PYTHON_DIR), where a command run from the build tree finds it.
/// Empty when neither holds tenon/plots.py.
std::string PlotsPythonDir() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed(TENON_PYTHON_INSTALL_DIR);
  if (installed.is_absolute()) candidates.push_back(installed);
  else if (!ec) candidates.push_back(exe.parent_path().parent_path() / installed);
  candidates.push_back(fs::path(TENON_PYTHON_DIR));
  for (const fs::path& dir : candidates)
    if (fs::is_regular_file(dir / "tenon" / "plots.py", ec)) return dir.lexically_normal().string();
  return "";
}

/// `python3 -m tenon.plots RESULTS`: its exit status.
int Plot(const std::string& results, const Options& options) {
  const std::string dir = PlotsPythonDir();
  if (dir.empty()) {
    std::cerr << "tenon bench: no tenon/plots.py beside this command (" TENON_PYTHON_INSTALL_DIR ") nor in the build tree ("
                 TENON_PYTHON_DIR ")\n";
    return -1;
  }
  Diagnose(options, "plots by " + dir + "/tenon/plots.py");
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    std::string path = dir;
    if (const char* p = std::getenv("PYTHONPATH")) path += std::string(":") + p;
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    dup2(STDERR_FILENO, STDOUT_FILENO);
    execl(TENON_PYTHON, TENON_PYTHON, "-m", "tenon.plots", results.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int Bench(const Options& options, int jobs, bool list, long run_index, long count) {
  const Suite suite = ReadSuite(options.file);
  if (list) {
    for (std::size_t i = 0; i < suite.runs.size(); ++i)
      std::cout << Json{{"index", i}, {"family", suite.runs[i].family}, {"size", suite.runs[i].size}, {"seed", suite.runs[i].seed}}.dump() << "\n";
    return 0;
  }
  if (jobs < 1) throw InvalidInput(SourceLocation{}, "--jobs " + std::to_string(jobs) + ": must be at least 1");
  if (run_index >= 0) {
    // One chunk of the suite, runs I to I + count - 1 (what a task of
    // `python3 -m tenon.sweep` runs): their lines in order, no progress.
    const auto total = static_cast<long>(suite.runs.size());
    if (run_index >= total)
      throw InvalidInput(SourceLocation{}, "--run " + std::to_string(run_index) + ": the suite has " +
                                               std::to_string(suite.runs.size()) + " runs");
    if (count < 1) throw InvalidInput(SourceLocation{}, "--count " + std::to_string(count) + ": must be at least 1");
    std::vector<std::size_t> chunk;
    for (long i = run_index; i < std::min(total, run_index + count); ++i) chunk.push_back(static_cast<std::size_t>(i));
    for (const std::string& line : RunAll(suite, chunk, jobs, options, false)) std::cout << line << "\n";
    return 0;
  }
  if (!options.output.empty()) WriteFileAtomically(options.output, "");  // fails now, not after the runs, if it cannot
  std::vector<std::size_t> indices(suite.runs.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
  const std::vector<std::string> lines = RunAll(suite, indices, jobs, options, true);
  std::string all;
  for (const std::string& l : lines) all += l + "\n";
  const std::string summary = Summary(lines);
  if (options.output.empty()) {
    std::cout << all;
    std::cerr << summary;
    return 0;
  }
  WriteFileAtomically(options.output, all);
  std::cout << summary;
  const int plotted = Plot(options.output, options);
  if (plotted != 0) std::cerr << "tenon bench: the plots were not drawn (python3 -m tenon.plots exited " << plotted << ")\n";
  return 0;
}

}  // namespace tenon::cli
