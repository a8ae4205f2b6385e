// `tenon solve`: poses of the non-fixed objects that satisfy the workspace's
// spatial relations, with the freedom left and the relations in conflict.

#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "warnings.hpp"
#include "format.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/assembly/relation_compiler.hpp"
#include "tenon/solver/solve.hpp"

namespace tenon::cli {

namespace {

using Json = nlohmann::ordered_json;

std::string Label(std::size_t index, const Relation& r) {
  std::string out = "relation " + std::to_string(index) + " (" + std::string(ToString(r.predicate)) + ":";
  for (const EntityRef& a : r.args) out += " " + a.object + "." + a.feature;
  return out + ")";
}

}  // namespace

int Solve(const Options& options) {
  const Workspace ws = LoadInput(options);
  assembly::RelationCompiler compiler(ws);
  for (std::size_t i = 0; i < ws.relations.size(); ++i) compiler.Add(ws.relations[i], Label(i, ws.relations[i]));
  const std::vector<int>& body_of = compiler.bodies();
  const solver::Summary s = solver::Solve(compiler.problem());
  Diagnose(options, "solve " + std::string(solver::SolveStatusName(s.status)) + " for " +
                        std::to_string(ws.relations.size()) + " relations at " +
                        std::to_string(static_cast<long>(ElapsedMs())) + " ms" +
                        (s.message.empty() ? "" : ": " + s.message));

  // Every non-fixed object: solved if in a relation, else where it was, free.
  struct Row {
    std::string name;
    kinematics::Pose pose;
    int dof;
    std::vector<std::string> motions;
  };
  std::vector<Row> rows;
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    const Object& obj = ws.objects[o];
    if (obj.fixed) continue;
    Row row{obj.name, obj.world_T_object, 6, {}};
    if (body_of[o] >= 0) {
      const auto& b = s.bodies[static_cast<std::size_t>(body_of[o])];
      row.pose = b.world_T_body;
      row.dof = b.dof;
      for (const auto& m : b.free_motions) row.motions.push_back(m.description);
    }
    rows.push_back(row);
  }
  const bool solved = s.IsSolved();
  if (options.json) {
    Json poses = Json::object(), dof = Json::object(), free = Json::object();
    for (const Row& row : rows) {
      const Eigen::Quaterniond q(row.pose.linear());
      const Eigen::Matrix4d m = row.pose.matrix();
      Json matrix = Json::array();
      for (int i = 0; i < 4; ++i) matrix.push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3)});
      const Eigen::Vector3d p = row.pose.translation();
      poses[row.name] = {{"position", {p.x(), p.y(), p.z()}}, {"rotation", {q.w(), q.x(), q.y(), q.z()}}, {"matrix", matrix}};
      dof[row.name] = row.dof;
      free[row.name] = row.motions;
    }
    Json relations = Json::array();
    for (std::size_t i = 0; i < s.relations.size(); ++i)
      relations.push_back({{"index", i}, {"residual", s.relations[i].residual}, {"satisfied", s.relations[i].satisfied}});
    Json out = {{"status", solver::SolveStatusName(s.status)}, {"poses", poses}, {"dof", dof},
                {"free_motions", free}, {"relations", relations}, {"redundant", s.redundant}};
    if (s.status == solver::SolveStatus::kInconsistent) out["conflicts"] = s.conflicts;
    if (s.status == solver::SolveStatus::kUndecided) out["unsatisfied"] = s.unsatisfied;
    if (!s.alternatives.empty()) {
      Json alts = Json::array();
      for (const auto& a : s.alternatives) alts.push_back(a.label);
      out["alternatives"] = alts;
    }
    AddWarnings(out);
    std::cout << out.dump(2) << "\n";
  } else {
    std::ostringstream os;
    os << "status: " << solver::SolveStatusName(s.status) << "\n";
    for (const Row& row : rows) {
      const Eigen::Vector3d p = row.pose.translation();
      const Eigen::Quaterniond q(row.pose.linear());
      os << "  " << row.name << " at (" << Num(p.x()) << ", " << Num(p.y()) << ", " << Num(p.z()) << ") rotation ("
         << Num(q.w()) << ", " << Num(q.x()) << ", " << Num(q.y()) << ", " << Num(q.z()) << "), " << row.dof
         << (row.dof == 1 ? " degree of freedom\n" : " degrees of freedom\n");
      for (const auto& m : row.motions) os << "    free: " << m << "\n";
    }
    for (int r : s.redundant) os << "  redundant: " << Label(static_cast<std::size_t>(r), ws.relations[static_cast<std::size_t>(r)]) << "\n";
    if (s.status == solver::SolveStatus::kUndecided) {
      os << "  not satisfied (no start converged; no conflict shown):\n";
      for (int r : s.unsatisfied) os << "    " << Label(static_cast<std::size_t>(r), ws.relations[static_cast<std::size_t>(r)]) << "\n";
    } else if (!solved) {
      os << "  these relations cannot hold together:\n";
      for (int r : s.conflicts) os << "    " << Label(static_cast<std::size_t>(r), ws.relations[static_cast<std::size_t>(r)]) << "\n";
    }
    std::cout << os.str();
  }
  if (s.status == solver::SolveStatus::kUndecided) {
    std::cerr << s.message << "\n";
    return 3;
  }
  if (!solved) {
    std::string names;
    for (int r : s.conflicts) names += (names.empty() ? "" : ", ") + Label(static_cast<std::size_t>(r), ws.relations[static_cast<std::size_t>(r)]);
    std::cerr << "inconsistent: " << names << "\n";
  }
  return solved ? 0 : 1;
}

}  // namespace tenon::cli
