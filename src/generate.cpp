// `tenon generate FAMILY --seed S [--size N]`: a random workspace of a
// documented family (docs/cli.md), as a workspace file. Every family puts a
// fixed plate at the origin (its top at z = 10 mm) with a grid of holes, and
// the moving parts in a row beside it on the bench, each resting on z = 0:
// no part starts inside another. The same family, seed and size give the
// same bytes (a mt19937_64, whose output the C++ standard fixes, reduced
// with % rather than a library distribution). The text is read back through
// the loader before it is written: a generated file is always valid.

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "format.hpp"
#include "generate.hpp"
#include "scene.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::cli {

namespace {

constexpr double kSpacing = 20;   // hole grid, mm
constexpr double kPlateHeight = 10;
constexpr double kHoleDepth = 8;
constexpr double kClearance = 0.2;
// A peg's or staple's body (its head), above the shafts: the shafts stand
// kHoleDepth out of its bottom face, so once they are in their holes the
// body rests on the plate's top and the gripper holds its sides above the
// plate (docs/commands.md, "Grasp": a finger grips a part above where it
// seats). A body whose shafts ran back into it would sink into the plate
// with them, and no finger could reach it there.
constexpr double kBodyHeight = 8;
// A nut of the bolts family: its height is the band of its thread, and of
// the bolt's upper thread; the bolt stands this much and 2 mm more above
// the plate once it is in its tapped hole, so the nut ends 2 mm above the
// plate's top. The widths differ from the tapped hole's (kHoleDepth) by more
// than `nearly_equal`, so a nut mates only a bolt's upper thread and a
// tapped hole only a bolt's lower one (docs/workspace-format.md, THREAD).
constexpr double kNutHeight = 5;
constexpr double kNutStandoff = 2;

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  int Below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  template <typename T>
  const T& Pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(Below(static_cast<int>(v.size())))]; }

 private:
  std::mt19937_64 engine_;
};

struct Hole {
  double x, y, diameter;
  bool tapped = false;  // an internal thread over its depth
  bool covered = false; // clutter stands on it
};

struct Mover {
  enum Kind { kPeg, kStaple, kBolt } kind;
  double diameter;
  double span = 0;    // staple: the distance between its two shafts
  bool nut = false;   // bolt: a nut threads onto its upper end (bolts family)
};

std::string V(double x, double y, double z) { return "[" + Num(x) + ", " + Num(y) + ", " + Num(z) + "]"; }

/// The workspace: a plate with `holes` on a `cols` x `rows` grid, the
/// movers beside it, clutter blocks standing on the covered holes.
std::string Emit(const std::string& family, std::uint64_t seed, int size, int cols, int rows,
                 const std::vector<Hole>& holes, const std::vector<Mover>& movers) {
  const double length = (cols - 1) * kSpacing + 30, width = (rows - 1) * kSpacing + 30;
  std::ostringstream os;
  os << "# tenon generate " << family << " --seed " << seed << " --size " << size << "\n";
  os << "tenon: 1\nunits: mm\nobjects:\n";
  os << "  plate:\n    shape: rectangular-plate\n    size: [" << Num(std::max(length, width)) << ", "
     << Num(std::min(length, width)) << ", " << Num(kPlateHeight) << "]\n";
  const bool turned = width > length;  // length runs along x: turn the grid when it is taller than wide
  os << "    fixed: true\n    pose: {position: [0, 0, " << Num(kPlateHeight / 2) << "]"
     << (turned ? ", rotation: [0.7071067811865476, 0, 0, 0.7071067811865476]" : "") << "}\n    features:\n";
  os << "      top: {type: rectangular-face, length: " << Num(std::max(length, width)) << ", width: "
     << Num(std::min(length, width)) << ", center: [0, 0, " << Num(kPlateHeight / 2) << "], normal: h-axis";
  os << ", inclusive: [";
  for (std::size_t i = 0; i < holes.size(); ++i) os << (i ? ", " : "") << "h" << i + 1;
  os << "]}\n";
  for (std::size_t i = 0; i < holes.size(); ++i) {
    const Hole& h = holes[i];
    // In the plate's frame: the grid turned back when the plate is.
    const double x = turned ? h.y : h.x, y = turned ? -h.x : h.y;
    os << "      h" << i + 1 << ": {type: cylindrical-hole, diameter: " << Num(h.diameter) << ", depth: " << Num(kHoleDepth)
       << ", center: " << V(x, y, kPlateHeight / 2) << ", normal: h-axis" << (h.tapped ? ", adjacent: [t" + std::to_string(i + 1) + "]" : "") << "}\n";
    if (h.tapped)
      // The thread's nominal diameter is the bolt's (a thread mates only an
      // equal one); the hole is the clearance wider than the bolt.
      os << "      t" << i + 1 << ": {type: thread, internal: true, diameter: " << Num(h.diameter - 2 * kClearance) << ", width: "
         << Num(kHoleDepth) << ", pitch: 1, center: " << V(x, y, kPlateHeight / 2) << ", normal: h-axis}\n";
  }
  // The movers in a row in front of the plate (y < 0), left to right.
  double x = -length / 2;
  const double y0 = -width / 2 - 40;
  std::vector<std::string> tasks;
  int counts[3] = {0, 0, 0};
  for (const Mover& m : movers) {
    // Pegs, staples and bolts without a nut: a body (a head) of
    // kBodyHeight with the shafts standing out below it, standing on the
    // shafts' ends. A bolt with a nut is a stud, long enough to stand above
    // the plate for the nut (and the gripper), and as wide as it is long (a
    // size is written largest first).
    const bool headed = m.kind != Mover::kBolt || !m.nut;
    const double height = headed ? kBodyHeight : kHoleDepth + kNutHeight + kNutStandoff;
    const double standing = headed ? kHoleDepth + kBodyHeight / 2 : height / 2;
    const double body = m.nut ? std::max(m.diameter + 6, height) : m.diameter + 6;
    const double extent = m.kind == Mover::kStaple ? m.span + body : body;
    const std::string name = std::string(m.kind == Mover::kPeg ? "peg-" : m.kind == Mover::kStaple ? "staple-" : "bolt-") +
                             std::to_string(++counts[m.kind]);
    os << "  " << name << ":\n    size: [" << Num(extent) << ", " << Num(body) << ", " << Num(height) << "]\n";
    os << "    pose: {position: " << V(x + extent / 2, y0, standing) << "}\n    features:\n";
    const std::string d = Num(m.diameter - kClearance);
    const double tip = -kBodyHeight / 2 - kHoleDepth;  // a shaft's free end, below the body
    if (m.kind == Mover::kPeg) {
      os << "      s1: {type: cylindrical-shaft, diameter: " << d << ", height: " << Num(kHoleDepth) << ", center: "
         << V(0, 0, tip) << ", normal: neg-h-axis}\n";
      tasks.push_back("fit " + name + " into plate");
    } else if (m.kind == Mover::kStaple) {
      for (int s = 0; s < 2; ++s)
        os << "      s" << s + 1 << ": {type: cylindrical-shaft, diameter: " << d << ", height: " << Num(kHoleDepth)
           << ", center: " << V((s ? 1 : -1) * m.span / 2, 0, tip) << ", normal: neg-h-axis}\n";
      tasks.push_back("double-insert " + name + " into plate");
    } else {
      // The lower end goes into a tapped hole: its shaft and thread are the
      // hole's depth long.
      const double end = headed ? tip : -height / 2;
      os << "      s1: {type: cylindrical-shaft, diameter: " << d << ", height: " << Num(kHoleDepth) << ", center: "
         << V(0, 0, end) << ", normal: neg-h-axis, adjacent: [t1]}\n";
      os << "      t1: {type: thread, internal: false, diameter: " << d << ", width: " << Num(kHoleDepth)
         << ", pitch: 1, center: " << V(0, 0, end) << ", normal: neg-h-axis}\n";
      tasks.push_back("thread plate with " + name);  // the enclosing (internal) thread first
      if (m.nut) {
        // The upper end: a thread of the nut's height, at the free end.
        os << "      t2: {type: thread, internal: false, diameter: " << d << ", width: " << Num(kNutHeight)
           << ", pitch: 1, center: " << V(0, 0, height / 2) << ", normal: h-axis}\n";
        x += extent + 10;
        // Its nut, next in the row: a block with a through hole and an
        // internal thread of the bolt's diameter, its mouth down (it is
        // threaded onto the bolt from above), resting on the bench.
        const std::string nut = "nut-" + std::to_string(counts[m.kind]);
        const double across = m.diameter + 6;
        os << "  " << nut << ":\n    size: [" << Num(across) << ", " << Num(across) << ", " << Num(kNutHeight) << "]\n";
        os << "    pose: {position: " << V(x + across / 2, y0, kNutHeight / 2) << "}\n    features:\n";
        os << "      h1: {type: cylindrical-hole, diameter: " << Num(m.diameter + kClearance) << ", depth: " << Num(kNutHeight)
           << ", center: " << V(0, 0, -kNutHeight / 2) << ", normal: neg-h-axis, adjacent: [t1]}\n";
        os << "      t1: {type: thread, internal: true, diameter: " << d << ", width: " << Num(kNutHeight)
           << ", pitch: 1, center: " << V(0, 0, -kNutHeight / 2) << ", normal: neg-h-axis}\n";
        tasks.push_back("thread " + nut + " with " + name);  // after its bolt is in the plate
        x += across + 10;
        continue;
      }
    }
    x += extent + 10;
  }
  // Clutter: a block standing on each covered hole (resting on the top).
  int clutter = 0;
  for (const Hole& h : holes) {
    if (!h.covered) continue;
    os << "  clutter-" << ++clutter << ":\n    size: [14, 14, 10]\n    pose: {position: " << V(h.x, h.y, kPlateHeight + 5)
       << "}\n    features:\n      bottom: {type: rectangular-face, length: 14, width: 14, center: [0, 0, -5], normal: neg-h-axis}\n";
  }
  os << "tasks:\n";
  for (const std::string& t : tasks) os << "  - " << t << "\n";
  return os.str();
}

/// Grid positions (x, y) of a cols x rows grid centred on the origin.
std::vector<std::pair<double, double>> Grid(int cols, int rows) {
  std::vector<std::pair<double, double>> out;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      out.emplace_back((c - (cols - 1) / 2.0) * kSpacing, (r - (rows - 1) / 2.0) * kSpacing);
  return out;
}

}  // namespace

const std::vector<std::string>& GeneratorFamilies() {
  static const std::vector<std::string> families = {"plates-and-pegs", "staples", "bolts", "mixed",
                                                    "symmetric", "pigeonholes", "clutter"};
  return families;
}

std::string GenerateWorkspace(const std::string& family, std::uint64_t seed, int size) {
  const auto& families = GeneratorFamilies();
  if (std::find(families.begin(), families.end(), family) == families.end()) {
    std::string list;
    for (const auto& f : families) list += (list.empty() ? "" : ", ") + f;
    throw InvalidInput(SourceLocation{}, "unknown family `" + family + "` (expected one of " + list + ")");
  }
  if (size < 1 || size > 200) throw InvalidInput(SourceLocation{}, "size " + std::to_string(size) + ": must be 1 to 200");
  Rng rng(seed);
  const std::vector<double> diameters = {4, 6, 8, 10};
  std::vector<Mover> movers;
  std::vector<Hole> holes;
  int cols = 0, rows = 0;
  if (family == "staples") {
    // One staple a row at least, spanning 1 or 2 grid steps; more columns
    // than needed leave choices.
    cols = 3 + rng.Below(3);
    rows = size;
    const double d = rng.Pick(diameters);
    for (int i = 0; i < size; ++i) movers.push_back({Mover::kStaple, d, kSpacing * (1 + rng.Below(2))});
    for (const auto& [x, y] : Grid(cols, rows)) holes.push_back({x, y, d + kClearance});
  } else {
    // Pegs (and bolts): as many holes as movers plus extras, on the smallest
    // square-ish grid that holds them.
    const bool identical = family == "symmetric" || family == "pigeonholes";
    const double d0 = rng.Pick(diameters);
    for (int i = 0; i < size; ++i) {
      Mover::Kind kind = Mover::kPeg;
      if (family == "bolts") kind = Mover::kBolt;
      if (family == "mixed") kind = rng.Below(3) == 0 ? Mover::kBolt : Mover::kPeg;
      movers.push_back({kind, identical ? d0 : rng.Pick(diameters), 0, family == "bolts"});
    }
    const int extra = family == "pigeonholes" ? -1 : family == "symmetric" ? 0 : family == "clutter" ? size : 1 + rng.Below(size + 1);
    const int n = std::max(1, size + extra);
    cols = 1;
    while (cols * cols < n) ++cols;
    rows = (n + cols - 1) / cols;
    const auto grid = Grid(cols, rows);
    std::vector<int> slots(grid.size());
    for (std::size_t i = 0; i < slots.size(); ++i) slots[i] = static_cast<int>(i);
    for (std::size_t i = slots.size(); i > 1; --i) std::swap(slots[i - 1], slots[static_cast<std::size_t>(rng.Below(static_cast<int>(i)))]);
    for (int i = 0; i < n; ++i) {
      const auto [x, y] = grid[static_cast<std::size_t>(slots[static_cast<std::size_t>(i)])];
      // A hole for each mover, in turn; the extras copy random movers.
      const Mover& m = i < static_cast<int>(movers.size()) ? movers[static_cast<std::size_t>(i)] : rng.Pick(movers);
      Hole h{x, y, m.diameter + kClearance, m.kind == Mover::kBolt};
      // Clutter stands on the extra holes (the movers' own stay free).
      h.covered = family == "clutter" && i >= size;
      holes.push_back(h);
    }
    // Holes in grid order, so that the file reads left to right.
    std::sort(holes.begin(), holes.end(), [](const Hole& a, const Hole& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  }
  const std::string text = Emit(family, seed, size, cols, rows, holes, movers);
  try {
    ParseWorkspace(text, "<generated " + family + ">");
  } catch (const InvalidInput& e) {
    // Not the user's input: the generator wrote something the loader refuses.
    throw std::runtime_error("tenon generate " + family + " wrote an invalid workspace: " + std::string(e.what()));
  }
  return text;
}

int Generate(const Options& options, const std::string& family, std::uint64_t seed, int size) {
  const std::string text = GenerateWorkspace(family, seed, size);
  if (options.output.empty() || options.output == "-")
    std::cout << text;
  else
    WriteFileAtomically(options.output, text);
  return 0;
}

}  // namespace tenon::cli
