// Path planning on randomised cluttered tables: a UR5e carries a peg from
// the bench to a fixed block's bore past N - 2 boxes strewn on the table.
//
//   tenon_motion_path_benchmark [--self-collision-cost] [TABLES] [N...]
//                                   (default 10 tables of 10, 30, 100 parts)
//
// With --self-collision-cost every table's step is planned twice in turn,
// with the robot's self-collision checks (the default) and without
// (PathOptions::self_collision = false), and a row is printed for each.
//
// Each table: the block at a random place 350 to 600 mm from the base, the
// peg at another, the clutter boxes (sides 20 to 80 mm, heights 20 to 120
// mm) uniform over the annulus 250 to 750 mm, none within 90 mm of the peg
// or the block (seed 11 + table). The plan and the commands come from the
// planner and the commands room; the figure is motion::PlanStep (two
// collision worlds built, the grasps' reach, the search, shortcut and
// smoothing, and the obstacles named on a failure), CPU time of the thread.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "tenon/commands/refine.hpp"
#include "tenon/motion/motion.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace {

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string Table(int parts, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double pi = 3.14159265358979323846;
  auto place = [&](double r0, double r1) {
    const double r = r0 + (r1 - r0) * u(rng), a = (2 * u(rng) - 1) * pi * 0.8;
    return std::pair<double, double>{r * std::cos(a), r * std::sin(a)};
  };
  const auto block = place(350, 600);
  std::pair<double, double> peg;
  do peg = place(350, 600);
  while (std::hypot(peg.first - block.first, peg.second - block.second) < 200);
  char buf[512];
  std::string y = "tenon: 1\nunits: mm\nobjects:\n";
  std::snprintf(buf, sizeof buf,
                "  block:\n    size: [80, 60, 40]\n    fixed: true\n    pose: {position: [%.3f, %.3f, 20]}\n    features:\n"
                "      bore: {type: cylindrical-hole, diameter: 10, depth: 20, center: [0, 0, 20], normal: h-axis}\n",
                block.first, block.second);
  y += buf;
  std::snprintf(buf, sizeof buf,
                "  peg:\n    size: [20, 20, 20]\n    pose: {position: [%.3f, %.3f, 25]}\n    features:\n"
                "      tip: {type: cylindrical-shaft, diameter: 9.8, height: 15, center: [0, 0, -10], normal: neg-h-axis}\n"
                "      side-1: {type: rectangular-face, length: 20, width: 20, center: [0, 10, 0], normal: w-axis}\n"
                "      side-2: {type: rectangular-face, length: 20, width: 20, center: [0, -10, 0], normal: neg-w-axis}\n",
                peg.first, peg.second);
  y += buf;
  for (int k = 0; k + 2 < parts; ++k) {
    std::pair<double, double> c;
    do c = place(250, 750);
    while (std::hypot(c.first - block.first, c.second - block.second) < 90 || std::hypot(c.first - peg.first, c.second - peg.second) < 90);
    double a = 20 + 60 * u(rng), b = 20 + 60 * u(rng), h = 20 + 100 * u(rng);
    double s[3] = {a, b, h};
    std::sort(s, s + 3, [](double p, double q) { return p > q; });
    // The box's largest side along x, its height along the world's z: a
    // turn about x puts the object's z (its smallest side) on the table
    // when the height is not the smallest.
    const bool upright = h >= s[2] + 1e-9;
    std::snprintf(buf, sizeof buf, "  clutter-%d:\n    size: [%.3f, %.3f, %.3f]\n    pose: {position: [%.3f, %.3f, %.3f]%s}\n", k,
                  s[0], s[1], s[2], c.first, c.second, upright ? (h == s[0] ? s[0] : s[1]) / 2 : s[2] / 2,
                  upright ? ", rotation: [0.7071068, 0.7071068, 0, 0]" : "");
    y += buf;
  }
  y += "tasks:\n  - fit peg into block\nrobot:\n  arm: ur5e\n  gripper: {opening: [0, 85], finger: [20, 8, 40]}\n";
  return y;
}

}  // namespace

struct Stats {
  std::vector<double> times, lengths;
  int ok = 0, planned = 0, searched = 0, most = 0;
};

void Print(const char* label, int parts, const Stats& st) {
  auto quantile = [](std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1))];
  };
  double total = 0;
  for (double t : st.times) total += t;
  std::printf("| %d%s | %d | %d/%d | %.3f | %.3f | %.3f | %.2f | %d | %d |\n", parts, label, st.planned, st.ok, st.planned,
              quantile(st.times, 0.5), quantile(st.times, 0.95), total, quantile(st.lengths, 0.5), st.searched, st.most);
}

int main(int argc, char** argv) {
  bool self_cost = false;
  int first = 1;
  if (argc > 1 && std::string(argv[1]) == "--self-collision-cost") {
    self_cost = true;
    first = 2;
  }
  const int tables = argc > first ? std::atoi(argv[first]) : 10;
  std::vector<int> sizes;
  for (int i = first + 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {10, 30, 100};
  std::printf("| parts | tables | success | median CPU s | p95 CPU s | total CPU s | median path length (rad) | searched (> 1 iteration) | max iterations |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (int parts : sizes) {
    Stats with, without;
    for (int t = 0; t < tables; ++t) {
      const std::string file = "/tmp/tenon_motion_bench_" + std::to_string(parts) + "_" + std::to_string(t) + ".yaml";
      if (FILE* f = std::fopen(file.c_str(), "w")) {
        const std::string y = Table(parts, 11u + static_cast<unsigned>(t));
        std::fwrite(y.data(), 1, y.size(), f);
        std::fclose(f);
      }
      const tenon::Workspace ws = tenon::LoadWorkspace(file);
      std::remove(file.c_str());
      const tenon::planner::PlanResult plan = tenon::planner::Plan(ws);
      if (plan.status != tenon::planner::PlanStatus::kPlanned) continue;
      const tenon::commands::Refinement refined = tenon::commands::Refine(ws, plan);
      if (!refined.ok) continue;
      const tenon::motion::RobotModel robot = *tenon::motion::MakeRobot(ws);
      const std::vector<tenon::motion::StepScene> scenes = tenon::motion::StepScenes(ws, refined.steps);
      for (int run = 0; run < (self_cost ? 2 : 1); ++run) {
        Stats& st = run == 0 ? with : without;
        tenon::motion::PathOptions options;
        options.self_collision = run == 0;
        ++st.planned;
        const double t0 = CpuSeconds();
        const tenon::motion::StepPath path = tenon::motion::PlanStep(ws, robot, scenes[0], options);
        st.times.push_back(CpuSeconds() - t0);
        if (path.iterations > 1) ++st.searched;
        st.most = std::max(st.most, path.iterations);
        if (path.ok) {
          ++st.ok;
          st.lengths.push_back(path.length);
        }
        std::fprintf(stderr, "%d parts, table %d%s: %s %.3f s, %d iterations%s%s\n", parts, t,
                     run == 0 ? "" : " (no self-collision)", path.ok ? "path" : "none", st.times.back(), path.iterations,
                     path.ok ? "" : ": ", path.ok ? "" : path.reason.c_str());
      }
    }
    Print(self_cost ? " with self-collision" : "", parts, with);
    if (self_cost) Print(" without", parts, without);
  }
  return 0;
}
