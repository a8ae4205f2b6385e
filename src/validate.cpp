// `tenon validate`: the object database of a workspace, as text or JSON.

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "warnings.hpp"
#include "format.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/assembly/geometric_model.hpp"

namespace tenon::cli {

namespace {

using Json = nlohmann::ordered_json;

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json Dimensions(const Feature& f) {
  Json d = Json::object();
  const FeatureTypeTraits& t = Traits(f.type);
  for (int i = 0; i < t.dimension_count; ++i) {
    const Dimension dim = t.dimensions[static_cast<std::size_t>(i)];
    if (dim == Dimension::kInternal)
      d[std::string(ToString(dim))] = f.internal;
    else
      d[std::string(ToString(dim))] = f.Value(dim);
  }
  return d;
}

std::string DimensionText(const Feature& f) {
  std::string out;
  const Json dims = Dimensions(f);
  for (const auto& [k, v] : dims.items()) {
    out += (out.empty() ? "" : " ") + k + " ";
    out += v.is_boolean() ? (v.get<bool>() ? "yes" : "no") : Num(v.get<double>());
  }
  return out;
}

Json WorkspaceJson(const Workspace& ws) {
  Json objects = Json::object();
  for (const Object& o : ws.objects) {
    Json features = Json::object();
    for (const Feature& f : o.features) {
      Json jf = {{"type", ToString(f.type)}, {"dimensions", Dimensions(f)},
                 {"center", Vec(f.center)}, {"normal", Vec(f.normal)}, {"hidden", f.hidden}};
      Json rel = Json::object();
      if (!f.adjacent.empty()) rel["adjacent"] = f.adjacent;
      if (!f.overlapping.empty()) rel["overlapping"] = f.overlapping;
      if (!f.inclusive.empty()) rel["inclusive"] = f.inclusive;
      if (!f.encompassing.empty()) rel["encompassing"] = f.encompassing;
      jf["relations"] = rel;
      if (!f.details.empty()) jf["details"] = f.details;
      features[f.name] = jf;
    }
    const Eigen::Quaterniond q(o.world_T_object.linear());
    Json jo = {{"shape", o.shape},
               {"size", Vec(o.size)},
               {"volume", o.volume},
               {"area", o.area},
               {"derived", Json::array()},
               {"pose", {{"position", Vec(o.world_T_object.translation())},
                         {"rotation", Json::array({q.w(), q.x(), q.y(), q.z()})}}},
               {"fixed", o.fixed}};
    if (o.size_derived) jo["derived"].push_back("size");
    if (o.volume_derived) jo["derived"].push_back("volume");
    if (o.area_derived) jo["derived"].push_back("area");
    if (!o.class_name.empty()) jo["class"] = o.class_name;
    if (!o.mesh.empty()) jo["mesh"] = o.mesh;
    jo["features"] = features;
    objects[o.name] = jo;
  }
  Json tasks = Json::array();
  for (std::size_t i = 0; i < ws.tasks.size(); ++i)
    tasks.push_back({{"task", i + 1}, {"instruction", ws.tasks[i].text},
                     {"operation", ToString(ws.tasks[i].operation)}});
  Json order = Json::array();
  for (auto [a, b] : ws.order) order.push_back(Json::array({a + 1, b + 1}));
  return {{"valid", true},
          {"units", ws.units},
          {"tolerances", {{"nearly_equal", ws.tolerances.nearly_equal}, {"close_fit", ws.tolerances.close_fit}}},
          {"objects", objects},
          {"tasks", tasks},
          {"order", order},
          {"relations", ws.relations.size()}};
}

std::string WorkspaceText(const Workspace& ws) {
  std::ostringstream os;
  std::size_t features = 0;
  for (const Object& o : ws.objects) features += o.features.size();
  os << ws.file << ": valid; " << ws.objects.size() << " objects, " << features << " features, "
     << ws.tasks.size() << " tasks, " << ws.relations.size() << " relations"
     << (ws.units.empty() ? "" : "; units " + ws.units) << "\n";
  os << "\nObjects\n";
  for (const Object& o : ws.objects) {
    const Eigen::Vector3d p = o.world_T_object.translation();
    os << "  " << o.name << (o.shape.empty() ? "" : " (" + o.shape + ")")
       << (o.class_name.empty() ? "" : " class " + o.class_name) << "\n"
       << "    size " << Num(o.size[0]) << " x " << Num(o.size[1]) << " x " << Num(o.size[2])
       << (o.size_derived ? " (derived)" : "") << ", volume " << Num(o.volume)
       << (o.volume_derived ? " (estimated)" : "") << ", area " << Num(o.area)
       << (o.area_derived ? " (estimated)" : "") << "\n"
       << "    at (" << Num(p.x()) << ", " << Num(p.y()) << ", " << Num(p.z()) << ")"
       << (o.fixed ? ", fixed" : "") << (o.mesh.empty() ? "" : ", mesh " + o.mesh) << "\n";
    for (const Feature& f : o.features) {
      os << "    " << o.name << "." << f.name << "  " << ToString(f.type) << "  " << DimensionText(f)
         << "  center (" << Num(f.center.x()) << ", " << Num(f.center.y()) << ", " << Num(f.center.z())
         << ") normal (" << Num(f.normal.x()) << ", " << Num(f.normal.y()) << ", " << Num(f.normal.z()) << ")"
         << (f.hidden ? "  hidden" : "") << "\n";
    }
  }
  os << "\nFeature graph\n";
  for (const Object& o : ws.objects) {
    bool any = false;
    for (const Feature& f : o.features) {
      std::string line;
      auto list = [&](const char* rel, const std::vector<std::string>& names) {
        if (names.empty()) return;
        line += std::string(line.empty() ? "" : "; ") + rel + " ";
        for (std::size_t i = 0; i < names.size(); ++i) line += (i ? ", " : "") + names[i];
      };
      list("adjacent", f.adjacent);
      list("overlapping", f.overlapping);
      list("inclusive", f.inclusive);
      if (!f.encompassing.empty()) list("encompassing", {f.encompassing});
      if (line.empty()) continue;
      os << "  " << o.name << "." << f.name << ": " << line << "\n";
      any = true;
    }
    if (!any) os << "  " << o.name << ": no relations\n";
  }
  if (!ws.tasks.empty()) {
    os << "\nTasks\n";
    for (std::size_t i = 0; i < ws.tasks.size(); ++i) os << "  " << i + 1 << ": " << ws.tasks[i].text << "\n";
  }
  if (!ws.order.empty()) {
    os << "\nOrder\n";
    for (auto [a, b] : ws.order) os << "  " << a + 1 << " precedes " << b + 1 << "\n";
  }
  return os.str();
}

}  // namespace

int Validate(const Options& options) {
  const Workspace ws = LoadInput(options);
  // Building the solid model checks every mesh (closed, manifold, oriented).
  const assembly::GeometricModel model(ws);
  if (options.json)
    std::cout << [&] { Json out = WorkspaceJson(ws); AddWarnings(out); return out; }().dump(2) << "\n";
  else
    std::cout << WorkspaceText(ws);
  return 0;
}

}  // namespace tenon::cli
