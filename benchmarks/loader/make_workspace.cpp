// Writes a large workspace file for the loading benchmark (README.md, "Loading
// a large workspace"): instances::ManyTasks (plates of holes, one peg per
// task) with every key written out, in YAML (block style, as a person
// writes it) or JSON.
//
//   tenon_make_workspace TASKS FEATURES SEED yaml|json > FILE

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "instances.hpp"

namespace {

std::string Num(double x) {
  std::ostringstream os;
  os.precision(17);  // every digit of a double, as a CAD export writes them
  os << x;
  return os.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]";
}

std::string Names(const std::vector<std::string>& names, bool json) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? ", " : "") + (json ? "\"" + names[i] + "\"" : names[i]);
  return out + "]";
}

/// The dimension keys of a feature and their values, in the file's order.
std::vector<std::pair<std::string, std::string>> Dimensions(const tenon::Feature& f) {
  std::vector<std::pair<std::string, std::string>> out;
  const tenon::FeatureTypeTraits& t = tenon::Traits(f.type);
  for (int i = 0; i < t.dimension_count; ++i) {
    const tenon::Dimension d = t.dimensions[static_cast<std::size_t>(i)];
    out.emplace_back(std::string(tenon::ToString(d)),
                     d == tenon::Dimension::kInternal ? (f.internal ? "true" : "false") : Num(f.Value(d)));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: tenon_make_workspace TASKS FEATURES SEED yaml|json\n";
    return 2;
  }
  const int tasks = std::atoi(argv[1]);
  const int features = std::atoi(argv[2]);
  const auto seed = static_cast<std::uint64_t>(std::strtoull(argv[3], nullptr, 10));
  const bool json = std::string(argv[4]) == "json";
  const tenon::Workspace ws = tenon::instances::ManyTasks(tasks, features, seed);
  std::string out;
  out.reserve(2u << 20);
  // Objects stand on a grid 30 units apart, so that no two overlap.
  auto position = [](std::size_t i) {
    return Eigen::Vector3d(30.0 * static_cast<double>(i % 40), 30.0 * static_cast<double>(i / 40), 0);
  };
  if (!json) {
    out += "# A generated workspace: " + std::to_string(ws.objects.size()) + " objects, " +
           std::to_string(ws.tasks.size()) + " tasks (tenon_make_workspace " + argv[1] + " " + argv[2] + " " +
           argv[3] + ").\ntenon: 1\nunits: mm\nobjects:\n";
    for (std::size_t i = 0; i < ws.objects.size(); ++i) {
      const tenon::Object& o = ws.objects[i];
      out += "  " + o.name + ":\n    shape: " + (o.name.rfind("plate", 0) == 0 ? "rectangular-plate" : "cylinder") +
             "\n    size: " + Vec(o.size) + "\n    volume: " + Num(o.volume) + "\n    area: " + Num(o.area) +
             "\n    fixed: false\n    friction: 0.3\n    pose:\n      position: " + Vec(position(i)) +
             "\n      rotation: [1, 0, 0, 0]\n    features:\n";
      for (const tenon::Feature& f : o.features) {
        out += "      " + f.name + ":\n        type: " + std::string(tenon::ToString(f.type)) + "\n";
        for (const auto& [k, v] : Dimensions(f)) out += "        " + k + ": " + v + "\n";
        out += "        center: " + Vec(f.center) + "\n        normal: " + Vec(f.normal) + "\n";
        if (!f.adjacent.empty()) out += "        adjacent: " + Names(f.adjacent, false) + "\n";
        out += "        chamfer: 0\n        grasp: true\n        hidden: false\n";
      }
    }
    out += "tasks:\n";
    for (const tenon::Task& t : ws.tasks) out += "  - " + t.text + "\n";
  } else {
    out += "{\"tenon\": 1, \"units\": \"mm\",\n \"objects\": {\n";
    for (std::size_t i = 0; i < ws.objects.size(); ++i) {
      const tenon::Object& o = ws.objects[i];
      out += std::string(i ? ",\n" : "") + "  \"" + o.name + "\": {\"shape\": \"" +
             (o.name.rfind("plate", 0) == 0 ? "rectangular-plate" : "cylinder") + "\", \"size\": " + Vec(o.size) + ", \"volume\": " + Num(o.volume) + ", \"area\": " + Num(o.area) +
             ", \"fixed\": false, \"friction\": 0.3" +
             ", \"pose\": {\"position\": " + Vec(position(i)) + ", \"rotation\": [1, 0, 0, 0]},\n   \"features\": {";
      for (std::size_t j = 0; j < o.features.size(); ++j) {
        const tenon::Feature& f = o.features[j];
        out += std::string(j ? ",\n    " : "\n    ") + "\"" + f.name + "\": {\"type\": \"" +
               std::string(tenon::ToString(f.type)) + "\"";
        for (const auto& [k, v] : Dimensions(f)) out += ", \"" + k + "\": " + v;
        out += ", \"center\": " + Vec(f.center) + ", \"normal\": " + Vec(f.normal);
        if (!f.adjacent.empty()) out += ", \"adjacent\": " + Names(f.adjacent, true);
        out += ", \"chamfer\": 0, \"grasp\": true, \"hidden\": false}";
      }
      out += "}}";
    }
    out += "},\n \"tasks\": [\n";
    for (std::size_t i = 0; i < ws.tasks.size(); ++i) out += std::string(i ? ",\n" : "") + "  \"" + ws.tasks[i].text + "\"";
    out += "]}\n";
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}
