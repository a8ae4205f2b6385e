// The plan as a scene for `tenon view` and `tenon export`.

#include "scene.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tenon/geometry/part_geometry.hpp"

namespace tenon::cli {

namespace {

namespace g = geometry;

// The part's solid as assembly::GeometricModel builds it (its constructor
// has already checked that it can be built): the geometric model keeps its
// solids private, so the scene builds its own copy by the same function.
g::PartGeometry PartOf(const Object& o) { return g::PartGeometry::FromObject(o); }

}  // namespace

PlanScene BuildScene(const Workspace& ws, const assembly::GeometricModel& model, const Options& options) {
  PlanScene scene;
  for (const Object& o : ws.objects) {
    const g::PartGeometry part = PartOf(o);
    scene.solids.push_back(part.solids());
    scene.boxes.push_back(part.bounding_box());
  }
  scene.plan = RunPlanner(ws, options, options.geometry ? &model : nullptr);
  scene.states.push_back(model.Initial());
  if (scene.plan.status != planner::PlanStatus::kPlanned) return scene;
  for (int t : scene.plan.sequence) {
    assembly::AssemblyState next = scene.states.back();
    const int node = scene.plan.network.Goal(t).subgoals.front();
    model.Execute(next, t, node, scene.plan.goals[static_cast<std::size_t>(t)].mating);
    scene.states.push_back(std::move(next));
  }
  return scene;
}

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& why) {
    throw InvalidInput(SourceLocation{path, 0, 0}, "cannot write " + path + ": " + why);
  };
  const fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) fail("it is a folder");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) fail("no folder " + dir.string());
  std::string temp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) fail(std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(temp.c_str());
      fail(why);
    }
    done += static_cast<std::size_t>(n);
  }
  // Readable as a file made by open(2) with the default mode would be.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    fail(why);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    fail(why);
  }
}

}  // namespace tenon::cli
