// tenon._tenon: the compiled core of the Python module `tenon`
// (python/README.md). A thin layer over the public C++ APIs: the workspace
// loader, planner::Plan with the geometric model's answerer and validator,
// solver::Solve (on a workspace or on a Problem built in Python), the
// geometric model's accessibility check and commands::Refine. Results are
// plain Python objects (dicts, lists, numpy arrays); tenon/__init__.py
// wraps them. tenon::InvalidInput becomes tenon.InputError with every
// diagnostic; no C++ exception reaches the interpreter unconverted.
//
// pybind11 reference: https://pybind11.readthedocs.io (exception
// translation: "Registering custom translators"; Eigen: pybind11/eigen.h).

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/assembly/relation_compiler.hpp"
#include "tenon/commands/json.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/core/error.hpp"
#include "tenon/core/text.hpp"
#include "tenon/pipeline/pipeline.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/solver/problem.hpp"
#include "tenon/solver/solve.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/task_language.hpp"
#include "tenon/workspace/operation.hpp"

namespace py = pybind11;

namespace tenon::python {

namespace {

/// A loaded workspace, shared by the Python objects that refer to it.
struct WorkspaceHandle {
  std::shared_ptr<const Workspace> ws;
};

/// The pose as the dict the Python side reads: `matrix` 4x4, `position` 3,
/// `quaternion` (w, x, y, z), all numpy arrays.
py::dict PoseDict(const kinematics::Pose& pose) {
  const Eigen::Quaterniond q(pose.linear());
  py::dict d;
  d["matrix"] = Eigen::Matrix4d(pose.matrix());
  d["position"] = Eigen::Vector3d(pose.translation());
  d["quaternion"] = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  return d;
}

/// A 4x4 homogeneous matrix from Python as a rigid pose.
kinematics::Pose PoseFrom(const Eigen::Matrix4d& m) {
  kinematics::Pose pose = kinematics::Pose::Identity();
  pose.linear() = m.block<3, 3>(0, 0);
  pose.translation() = m.block<3, 1>(0, 3);
  return pose;
}

struct PlanArgs {
  std::optional<std::string> answers;  // "yes", "no" or None
  std::string search = "fast";
  bool geometry = true;
  long max_steps = 0;
  bool trace = false;
};

/// Plans through the pipeline the command uses (tenon/pipeline), so that
/// both give the same answers: the solid model, then `answers`, answer the
/// questions; with `commands` the commands' feasibility checks the plan and
/// the outcome holds the refinement; with an arm, the robot's paths check it.
pipeline::Outcome RunPlan(const Workspace& ws, const PlanArgs& args, const assembly::GeometricModel* model,
                          bool with_commands = false) {
  const std::optional<planner::SearchStrategy> strategy = pipeline::SearchStrategyNamed(args.search);
  if (!strategy)
    throw InvalidInput(SourceLocation{}, "search: `" + args.search + "` is not fast or chronological");
  if (args.answers && *args.answers != "yes" && *args.answers != "no")
    throw InvalidInput(SourceLocation{}, "answers: `" + *args.answers + "` is not yes, no or None");
  if (args.max_steps < 0) throw InvalidInput(SourceLocation{}, "max_steps: must be >= 0");
  pipeline::Options options;
  options.plan.trace = args.trace;
  options.plan.search = *strategy;
  if (args.max_steps > 0) options.plan.max_steps = args.max_steps;
  options.model = model;
  std::optional<planner::FixedAnswerer> fallback;
  if (args.answers) fallback.emplace(*args.answers == "yes");
  if (fallback) options.fallback = &*fallback;
  options.commands = with_commands;
  return pipeline::Run(ws, options);
}

/// The plan as the CLI's `plan --json` document says it (task numbers from 1).
py::dict PlanDict(const pipeline::Outcome& outcome, const PlanArgs& args, bool with_commands) {
  const planner::PlanResult& r = outcome.plan;
  py::dict out;
  out["status"] = planner::ToString(r.status);
  py::list sequence;
  for (int t : r.sequence) sequence.append(t + 1);
  out["sequence"] = sequence;
  py::list goals;
  for (const auto& g : r.goals) {
    py::dict d;
    d["task"] = g.task + 1;
    d["instruction"] = g.instruction;
    d["operation"] = std::string(ToString(g.operation));
    py::list mating;
    for (const auto& [a, b] : g.mating_names) mating.append(py::make_tuple(a, b));
    d["mating"] = mating;
    d["confidence"] = g.confidence;
    d["alternatives"] = g.alternatives;
    for (const StructureSlot& slot : Spec(g.operation).Slots(g.op)) d[py::str(std::string(slot.key))] = slot.value;
    goals.append(d);
  }
  out["goals"] = goals;
  py::list questions;
  for (const auto& q : r.questions) {
    py::dict d;
    d["text"] = q.text;
    d["answer"] = q.accessible ? "yes" : "no";
    d["by"] = planner::ToString(q.by);
    questions.append(d);
  }
  out["questions"] = questions;
  out["explanation"] = r.explanation;
  py::dict search;
  search["strategy"] = args.search;
  search["steps"] = r.stats.steps;
  search["backtracks"] = r.stats.backtracks;
  search["conflicts"] = r.stats.conflicts;
  search["orders_tried"] = r.stats.orders_tried;
  out["search"] = search;
  out["trace"] = r.trace;
  py::list rejected;
  for (const auto& g : r.nogoods) rejected.append(g.reason);
  out["geometry_rejections"] = rejected;
  if (with_commands) {
    if (r.status != planner::PlanStatus::kPlanned) {
      out["commands_failure"] = "the plan is " + planner::ToString(r.status);
    } else {
      const commands::Refinement& refined = *outcome.refinement;
      if (refined.ok)
        out["steps_json"] = commands::StepsJson(refined.steps);
      else
        out["commands_failure"] = refined.reason;
    }
  }
  return out;
}

py::dict Plan(const WorkspaceHandle& h, const PlanArgs& args, bool with_commands) {
  std::optional<assembly::GeometricModel> model;
  if (args.geometry) model.emplace(*h.ws);
  return PlanDict(RunPlan(*h.ws, args, model ? &*model : nullptr, with_commands), args, with_commands);
}

py::dict Access(const WorkspaceHandle& h, int after, const std::string& feature, const PlanArgs& args) {
  const Workspace& ws = *h.ws;
  std::string why;
  const std::optional<FeatureId> id = FeatureNamed(ws, feature, &why);
  if (!id) throw InvalidInput(SourceLocation{}, "feature " + feature + ": " + why);
  const Object& o = ws.objects[static_cast<std::size_t>(id->object)];
  const std::string& fname = o.features[static_cast<std::size_t>(id->feature)].name;
  if (after < 0 || after > static_cast<int>(ws.tasks.size()))
    throw InvalidInput(SourceLocation{}, "after " + std::to_string(after) + ": must be 0 to " +
                                             std::to_string(ws.tasks.size()) + ", the number of tasks");
  const assembly::GeometricModel model(ws);
  const planner::PlanResult plan = RunPlan(ws, args, args.geometry ? &model : nullptr).plan;
  py::dict out;
  out["feature"] = o.name + "." + fname;
  out["after"] = after;
  out["blocked_by"] = py::list();
  out["accessible"] = py::none();
  if (plan.status != planner::PlanStatus::kPlanned) {
    out["status"] = planner::ToString(plan.status);
    out["explanation"] = plan.explanation;
    return out;
  }
  const assembly::AssemblyState state = pipeline::StateAfter(model, plan, after);
  const geometry::AccessResult a = model.Check(state, *id);
  if (a.status == geometry::AccessStatus::kUndecided) {
    out["status"] = "undecided";
    out["explanation"] = a.reason;
    return out;
  }
  out["status"] = "answered";
  out["accessible"] = a.status == geometry::AccessStatus::kAccessible;
  out["blocked_by"] = a.blocked_by;
  out["explanation"] = a.reason;
  return out;
}

py::dict SummaryDict(const solver::Summary& s, const std::vector<std::string>& names,
                     const std::vector<kinematics::Pose>& poses, const std::vector<int>& dof,
                     const std::vector<std::vector<std::string>>& motions) {
  py::dict out;
  out["status"] = solver::SolveStatusName(s.status);
  py::dict p, d, m;
  for (std::size_t i = 0; i < names.size(); ++i) {
    p[py::str(names[i])] = PoseDict(poses[i]);
    d[py::str(names[i])] = dof[i];
    m[py::str(names[i])] = motions[i];
  }
  out["poses"] = p;
  out["dof"] = d;
  out["free_motions"] = m;
  py::list relations;
  for (std::size_t i = 0; i < s.relations.size(); ++i) {
    py::dict r;
    r["index"] = i;
    r["residual"] = s.relations[i].residual;
    r["satisfied"] = s.relations[i].satisfied;
    relations.append(r);
  }
  out["relations"] = relations;
  out["redundant"] = s.redundant;
  out["conflicts"] = s.conflicts;
  out["unsatisfied"] = s.unsatisfied;
  py::list alternatives;
  for (const auto& a : s.alternatives) alternatives.append(a.label);
  out["alternatives"] = alternatives;
  out["message"] = s.message;
  return out;
}

/// `tenon solve` on a workspace: every non-fixed object, solved if in a
/// relation, else where it was with 6 degrees of freedom.
py::dict SolveWorkspace(const WorkspaceHandle& h) {
  const Workspace& ws = *h.ws;
  assembly::RelationCompiler compiler(ws);
  for (std::size_t i = 0; i < ws.relations.size(); ++i) {
    const Relation& r = ws.relations[i];
    std::string label = "relation " + std::to_string(i) + " (" + std::string(ToString(r.predicate)) + ":";
    for (const EntityRef& a : r.args) label += " " + a.object + "." + a.feature;
    compiler.Add(r, label + ")");
  }
  const std::vector<int>& body_of = compiler.bodies();
  const solver::Summary s = solver::Solve(compiler.problem());
  std::vector<std::string> names;
  std::vector<kinematics::Pose> poses;
  std::vector<int> dof;
  std::vector<std::vector<std::string>> motions;
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    const Object& obj = ws.objects[o];
    if (obj.fixed) continue;
    names.push_back(obj.name);
    poses.push_back(obj.world_T_object);
    dof.push_back(6);
    motions.emplace_back();
    if (body_of[o] >= 0) {
      const auto& b = s.bodies[static_cast<std::size_t>(body_of[o])];
      poses.back() = b.world_T_body;
      dof.back() = b.dof;
      for (const auto& m : b.free_motions) motions.back().push_back(m.description);
    }
  }
  return SummaryDict(s, names, poses, dof, motions);
}

/// solver::Solve on a Problem built in Python: every body, fixed or not.
py::dict SolveProblem(const solver::Problem& problem) {
  const solver::Summary s = solver::Solve(problem);
  std::vector<std::string> names;
  std::vector<kinematics::Pose> poses;
  std::vector<int> dof;
  std::vector<std::vector<std::string>> motions;
  for (const auto& b : s.bodies) {
    names.push_back(b.name);
    poses.push_back(b.world_T_body);
    dof.push_back(b.dof);
    motions.emplace_back();
    for (const auto& m : b.free_motions) motions.back().push_back(m.description);
  }
  return SummaryDict(s, names, poses, dof, motions);
}

solver::Entity MakeEntity(const std::string& kind, int body, const Eigen::Vector3d& point,
                          const Eigen::Vector3d& direction, double width) {
  if (kind == "point") return solver::Entity::MakePoint(body, point);
  if (kind == "axis") return solver::Entity::MakeAxis(body, kinematics::Axis{point, direction});
  if (kind == "plane") return solver::Entity::MakePlane(body, kinematics::Plane{point, direction});
  if (kind == "thread") return solver::Entity::MakeThread(body, kinematics::Axis{point, direction}, width);
  throw InvalidInput(SourceLocation{}, "entity kind `" + kind + "` is not point, axis, plane or thread");
}

py::dict WorkspaceSummary(const WorkspaceHandle& h) {
  const Workspace& ws = *h.ws;
  py::dict out;
  out["file"] = ws.file;
  out["units"] = ws.units;
  py::list objects;
  for (const Object& o : ws.objects) {
    py::dict d;
    d["name"] = o.name;
    d["shape"] = o.shape;
    d["fixed"] = o.fixed;
    d["pose"] = PoseDict(o.world_T_object);
    std::vector<std::string> features;
    for (const Feature& f : o.features) features.push_back(f.name);
    d["features"] = features;
    objects.append(d);
  }
  out["objects"] = objects;
  std::vector<std::string> tasks;
  for (const Task& t : ws.tasks) tasks.push_back(t.text);
  out["tasks"] = tasks;
  out["relations"] = ws.relations.size();
  return out;
}

}  // namespace

}  // namespace tenon::python

PYBIND11_MODULE(_tenon, m) {
  using namespace tenon::python;
  m.doc() = "The compiled core of the tenon module (python/README.md); use `import tenon`.";

  // tenon.InputError(ValueError): .diagnostics is a list of
  // (file, line, column, message); the Python side makes them objects.
  static py::exception<tenon::InvalidInput> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tenon::InvalidInput& e) {
      py::list diagnostics;
      for (const tenon::Diagnostic& d : e.diagnostics())
        diagnostics.append(py::make_tuple(d.location.file, d.location.line, d.location.column, d.message));
      py::object error = py::reinterpret_borrow<py::object>(input_error.ptr())(py::str(e.what()));
      error.attr("diagnostics") = diagnostics;
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const tenon::InvalidArgument& e) {
      // A value passed to the API that breaks a contract: bad input too.
      py::list diagnostics;
      diagnostics.append(py::make_tuple("", 0, 0, std::string(e.what())));
      py::object error = py::reinterpret_borrow<py::object>(input_error.ptr())(py::str(std::string("error: ") + e.what()));
      error.attr("diagnostics") = diagnostics;
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });

  py::class_<WorkspaceHandle>(m, "Workspace")
      .def("summary", &WorkspaceSummary);

  m.def("load", [](const std::string& path) { return WorkspaceHandle{std::make_shared<const tenon::Workspace>(tenon::LoadWorkspace(path))}; },
        py::arg("path"));
  m.def("loads",
        [](const std::string& text, const std::string& file, const std::string& base_dir) {
          return WorkspaceHandle{std::make_shared<const tenon::Workspace>(tenon::ParseWorkspace(text, file, base_dir))};
        },
        py::arg("text"), py::arg("file") = "<string>", py::arg("base_dir") = ".");

  py::class_<PlanArgs>(m, "PlanArgs")
      .def(py::init<>())
      .def_readwrite("answers", &PlanArgs::answers)
      .def_readwrite("search", &PlanArgs::search)
      .def_readwrite("geometry", &PlanArgs::geometry)
      .def_readwrite("max_steps", &PlanArgs::max_steps)
      .def_readwrite("trace", &PlanArgs::trace);

  m.def("plan", &Plan, py::arg("workspace"), py::arg("args"), py::arg("commands"));
  // For benchmarks/python_overhead.py: `count` plans of the workspace timed
  // in C++, each building the geometric model as tenon.plan does, with no
  // Python in the loop: (seconds per call, search steps summed).
  m.def("time_plan_in_cpp", [](const WorkspaceHandle& h, const PlanArgs& args, int count) {
    long steps = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
      std::optional<tenon::assembly::GeometricModel> model;
      if (args.geometry) model.emplace(*h.ws);
      const tenon::planner::PlanResult r = RunPlan(*h.ws, args, model ? &*model : nullptr).plan;
      steps += r.stats.steps;  // used, so that nothing is optimised away
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / count;
    return py::make_tuple(seconds, steps);
  }, py::arg("workspace"), py::arg("args"), py::arg("count"));
  m.def("access", &Access, py::arg("workspace"), py::arg("after"), py::arg("feature"), py::arg("args"));
  m.def("solve_workspace", &SolveWorkspace, py::arg("workspace"));

  py::class_<tenon::solver::Entity>(m, "Entity");
  m.def("make_entity", &MakeEntity, py::arg("kind"), py::arg("body"), py::arg("point"),
        py::arg("direction"), py::arg("width"));
  py::class_<tenon::solver::Problem>(m, "Problem")
      .def(py::init<>())
      .def("add_body",
           [](tenon::solver::Problem& p, const std::string& name, const Eigen::Matrix4d& pose, bool fixed) {
             return p.AddBody(name, PoseFrom(pose), fixed);
           },
           py::arg("name"), py::arg("pose"), py::arg("fixed"))
      .def("add_relation",
           [](tenon::solver::Problem& p, const std::string& predicate, const std::vector<tenon::solver::Entity>& args,
              std::optional<double> offset, std::optional<double> value, const std::string& label) {
             const auto kind = tenon::kinematics::ParsePredicate(predicate);
             if (!kind) throw tenon::InvalidInput(tenon::SourceLocation{}, "relation: unknown predicate `" + predicate + "`");
             tenon::solver::Relation r;
             r.kind = *kind;
             r.arguments = args;
             r.offset = offset;
             r.value = value;
             r.label = label;
             return p.AddRelation(std::move(r));
           },
           py::arg("predicate"), py::arg("args"), py::arg("offset"), py::arg("value"), py::arg("label"))
      .def("body_count", [](const tenon::solver::Problem& p) { return p.bodies().size(); })
      .def("relation_count", [](const tenon::solver::Problem& p) { return p.relations().size(); });
  m.def("solve_problem", &SolveProblem, py::arg("problem"));
}
