#include "instances.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace tenon::instances {

namespace {

Feature Hole(const std::string& name, double diameter, double depth, Eigen::Vector3d center) {
  Feature f;
  f.name = name;
  f.type = FeatureType::kCylindricalHole;
  f.diameter = diameter;
  f.depth = depth;
  f.center = center;
  f.normal = Eigen::Vector3d::UnitZ();
  return f;
}

Feature Shaft(const std::string& name, double diameter, double height, Eigen::Vector3d center) {
  Feature f;
  f.name = name;
  f.type = FeatureType::kCylindricalShaft;
  f.diameter = diameter;
  f.height = height;
  f.center = center;
  f.normal = -Eigen::Vector3d::UnitZ();
  return f;
}

Feature Thread(const std::string& name, bool internal, double diameter, double pitch, Eigen::Vector3d center) {
  Feature f;
  f.name = name;
  f.type = FeatureType::kThread;
  f.internal = internal;
  f.diameter = diameter;
  f.width = 1.0;
  f.pitch = pitch;
  f.center = center;
  f.normal = Eigen::Vector3d(0, 0, internal ? 1.0 : -1.0);
  return f;
}

void Relate(Object& o, const std::string& a, const std::string& b) {
  Feature* fa = nullptr;
  Feature* fb = nullptr;
  for (Feature& f : o.features) {
    if (f.name == a) fa = &f;
    if (f.name == b) fb = &f;
  }
  fa->adjacent.push_back(b);
  fb->adjacent.push_back(a);
}

Object Part(const std::string& name, Eigen::Vector3d size) {
  Object o;
  o.name = name;
  o.size = size;
  o.volume = size.prod();
  o.area = 2 * (size.x() * size.y() + size.x() * size.z() + size.y() * size.z());
  return o;
}

Task MakeTask(Operation op, const std::string& first, const std::string& second) {
  Task t;
  t.operation = op;
  t.first = first;
  t.second = second;
  t.text = std::string(ToString(op)) + " " + first + (op == Operation::kThread ? " with " : " into ") + second;
  return t;
}

}  // namespace

Workspace RandomWorkspace(std::uint64_t seed, const RandomOptions& options) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto chance = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
  const double kDiameters[] = {0.5, 1.0, 1.5};
  const double kPitches[] = {0.5, 0.75, 1.0};
  Workspace ws;
  ws.file = "random-" + std::to_string(seed);
  std::vector<std::string> plates;
  for (int p = 0; p < options.plates; ++p) {
    Object plate = Part("plate" + std::to_string(p + 1), {10, 10, 1});
    for (int h = 0; h < options.holes_per_plate; ++h) {
      // Holes on a grid 2 apart, so that distances repeat and double pegs
      // find several pairs.
      const Eigen::Vector3d c(2.0 * (h % 4), 2.0 * (h / 4), 0.5);
      const std::string hole = "h" + std::to_string(h + 1);
      plate.features.push_back(Hole(hole, kDiameters[uniform(0, 2)], 1.0, c));
      if (chance(options.thread_chance)) {
        const std::string thr = "t" + std::to_string(h + 1);
        plate.features.push_back(Thread(thr, true, plate.features.back().diameter, kPitches[uniform(0, 2)], c));
        Relate(plate, hole, thr);
      }
    }
    plates.push_back(plate.name);
    ws.objects.push_back(std::move(plate));
  }
  auto plate_of = [&]() { return plates[static_cast<std::size_t>(uniform(0, options.plates - 1))]; };
  for (int i = 0; i < options.pegs; ++i) {
    Object peg = Part("peg" + std::to_string(i + 1), {2, 1, 1});
    const double d = kDiameters[uniform(0, 2)] * (chance(0.5) ? 1.0 : 0.9);
    peg.features.push_back(Shaft("s", d, 2, {0, 0, -0.5}));
    if (chance(0.5)) {
      Feature end;
      end.name = "e";
      end.type = FeatureType::kCircularFace;
      end.diameter = d;
      end.center = {0, 0, 0.5};
      peg.features.push_back(end);
      Relate(peg, "s", "e");
    }
    ws.tasks.push_back(MakeTask(Operation::kFit, peg.name, plate_of()));
    ws.objects.push_back(std::move(peg));
  }
  for (int i = 0; i < options.bolts; ++i) {
    Object bolt = Part("bolt" + std::to_string(i + 1), {3, 1, 1});
    bolt.features.push_back(Thread("x", false, kDiameters[uniform(0, 2)], kPitches[uniform(0, 2)], {0, 0, -1}));
    ws.tasks.push_back(MakeTask(Operation::kThread, plate_of(), bolt.name));
    ws.objects.push_back(std::move(bolt));
  }
  for (int i = 0; i < options.double_pegs; ++i) {
    Object dp = Part("dpeg" + std::to_string(i + 1), {4, 1, 1});
    const double spacing = chance(0.8) ? 2.0 : 2.0 * std::sqrt(2.0);
    dp.features.push_back(Shaft("a", kDiameters[uniform(0, 1)], 1, {-spacing / 2, 0, -0.5}));
    dp.features.push_back(Shaft("b", kDiameters[uniform(0, 1)], 1, {spacing / 2, 0, -0.5}));
    ws.tasks.push_back(MakeTask(Operation::kDoubleInsert, dp.name, plate_of()));
    ws.objects.push_back(std::move(dp));
  }
  std::shuffle(ws.tasks.begin(), ws.tasks.end(), rng);
  if (options.partial_order && ws.tasks.size() > 1) {
    ws.has_order = true;
    const int n = static_cast<int>(ws.tasks.size());
    for (int k = 0; k < n / 2; ++k) {
      int a = uniform(1, n), b = uniform(1, n);
      if (a == b) continue;
      if (a > b) std::swap(a, b);  // lower before higher: never a cycle
      ws.order.emplace_back(a - 1, b - 1);
    }
  }
  return ws;
}

Workspace PegsIntoHoles(int pegs, int holes) {
  Workspace ws;
  ws.file = "pegs-into-holes";
  Object plate = Part("plate", {static_cast<double>(holes) + 1, 2, 1});
  for (int h = 0; h < holes; ++h)
    plate.features.push_back(Hole("h" + std::to_string(h + 1), 0.5, 1, {static_cast<double>(h), 0, 0.5}));
  ws.objects.push_back(std::move(plate));
  for (int p = 0; p < pegs; ++p) {
    Object peg = Part("peg" + std::to_string(p + 1), {2, 0.5, 0.5});
    peg.features.push_back(Shaft("s", 0.5, 2, {0, 0, -1}));
    ws.tasks.push_back(MakeTask(Operation::kFit, peg.name, "plate"));
    ws.objects.push_back(std::move(peg));
  }
  return ws;
}

Workspace ManyTasks(int tasks, int features, std::uint64_t seed, double pitch) {
  std::mt19937_64 rng(seed);
  Workspace ws;
  ws.file = "many-tasks";
  const double kDiameters[] = {0.5, 0.8, 1.0, 1.2, 1.5};
  // Plates of 100 holes each; the rest of the features are pegs' ends.
  const int hole_budget = std::max(tasks, features - 2 * tasks);
  const int plates = (hole_budget + 99) / 100;
  int made = 0;
  for (int p = 0; p < plates; ++p) {
    // The grid's centre stays where the pitch of 0.2 puts it, (0.9, 0.9);
    // with that pitch the holes are exactly where they always were.
    const double side = std::max(20.0, 10 * pitch + 4);
    const double shift = (pitch - 0.2) * 4.5;
    Object plate = Part("plate" + std::to_string(p + 1), {side, side, 1});
    // Any other pitch lays the workspace out for a gripper: the plates in a
    // row along x, 5 apart (with 0.2 they all stay at the origin).
    if (pitch != 0.2) plate.world_T_object.translation() = Eigen::Vector3d(p * (side + 5), 0, 0.5);
    for (int h = 0; h < 100 && made < hole_budget; ++h, ++made)
      plate.features.push_back(Hole("h" + std::to_string(h + 1), kDiameters[made % 5], 1,
                                    {pitch * (h % 10) - shift, pitch * (h / 10) - shift, 0.5}));
    ws.objects.push_back(std::move(plate));
  }
  for (int t = 0; t < tasks; ++t) {
    Object peg = Part("peg" + std::to_string(t + 1), {2, 1, 1});
    const double d = kDiameters[std::uniform_int_distribution<int>(0, 4)(rng)];
    peg.features.push_back(Shaft("s", d, 2, {0, 0, -1}));
    Feature end;
    end.name = "e";
    end.type = FeatureType::kCircularFace;
    end.diameter = d;
    end.center = {0, 0, 1};
    peg.features.push_back(end);
    Relate(peg, "s", "e");
    // ... and the pegs lying in rows of 100, 3 apart, beyond the plates' +y
    // edge (with 0.2 they all start at the origin).
    if (pitch != 0.2) {
      const double side = std::max(20.0, 10 * pitch + 4);
      peg.world_T_object.translation() = Eigen::Vector3d(3.0 * (t % 100), side / 2 + 5 + 3.0 * (t / 100), 0.5);
    }
    const std::string plate = "plate" + std::to_string(t % plates + 1);
    ws.tasks.push_back(MakeTask(Operation::kFit, peg.name, plate));
    ws.objects.push_back(std::move(peg));
  }
  return ws;
}

}  // namespace tenon::instances
