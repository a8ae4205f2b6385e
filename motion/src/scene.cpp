// The collision world of a step, in FCL (Pan, Chitta and Manocha, "FCL: A
// General Purpose Library for Collision and Proximity Queries", ICRA 2012):
// the parts as BVH models (OBBRSS) of their solids, registered in a dynamic
// AABB tree (the broad phase); the arm's links as capsules, the palm and
// fingers as boxes, the carried parts as BVH models (exact) or their
// inflated bounding boxes (the planner's model); the table a half space.

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "tenon/core/error.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/motion/motion.hpp"

namespace tenon::motion {

namespace g = tenon::geometry;
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

namespace {

/// The part's solid model as the geometric model builds it (its mesh, or
/// its box or cylinder along its own axes with shafts and threads; holes
/// are cavities there and solid here).
g::PartGeometry PartOf(const Object& o) { return g::PartGeometry::FromObject(o); }

std::shared_ptr<Bvh> MakeBvh(const g::PartGeometry& part) {
  auto model = std::make_shared<Bvh>();
  model->beginModel();
  for (const g::TriangleMesh& mesh : part.solids()) {
    std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
      triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
    model->addSubModel(points, triangles);
  }
  model->endModel();
  return model;
}

/// A pose taking z to the segment a -> b, centred on it.
Pose SegmentPose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Pose p = Pose::Identity();
  const Eigen::Vector3d d = b - a;
  if (d.norm() > 0) p.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized()).toRotationMatrix();
  p.translation() = (a + b) / 2;
  return p;
}

}  // namespace

struct Scene::Impl {
  const Workspace* ws = nullptr;
  const RobotModel* robot = nullptr;
  int n_objects = 0;
  // Obstacles: the parts not carried, and the table.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;  // per object (null for carried)
  std::vector<int> obstacle_ids;                                  // user data: the object index
  std::vector<bool> enabled;                                      // per object, and the table last
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager;
  std::unique_ptr<fcl::CollisionObjectd> table;
  // Robot bodies.
  enum class Kind { kLink, kPalm, kFinger, kHeld };
  struct Body {
    Kind kind;
    int index;             // link segment's joint (1-based), finger 1/2, carried object
    double length = 0;     // capsule
    Pose tool_T_body = Pose::Identity();  // palm, fingers, carried
    std::unique_ptr<fcl::CollisionObjectd> object;
    bool touches_table = true;  // the base column stands on it
  };
  std::vector<Body> bodies;
  std::vector<int> segment_joint;  // link bodies: 0 = d part, 1 = a part of joint index
  Pose tool_T_moving = Pose::Identity();
  StepScene step;
  std::vector<Pose> object_T_body;  // per body: carried part's frame to its collision body
  // Pairs of robot bodies checked against each other (self-collision),
  // lower index first.
  std::vector<std::pair<int, int>> self_pairs;
  bool self_collision = true;  // SetSelfCollision
  mutable long checks = 0;
  double bench_top = 0;                   // the lowest part's lowest point
  std::vector<Eigen::AlignedBox3d> boxes; // per object, its own frame
};

Scene::Scene(const Workspace& ws, const RobotModel& robot, const StepScene& step, double margin)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.ws = &ws;
  m.robot = &robot;
  m.n_objects = static_cast<int>(ws.objects.size());
  m.obstacles.resize(ws.objects.size());
  m.obstacle_ids.resize(ws.objects.size() + 1);
  m.enabled.assign(ws.objects.size() + 1, true);
  m.manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  auto carried = [&](int o) { return std::find(step.carried.begin(), step.carried.end(), o) != step.carried.end(); };
  // The table: just below the lowest part on the bench (their initial poses).
  double lowest = 0;
  bool any = false;
  std::vector<std::shared_ptr<Bvh>> bvhs(ws.objects.size());
  std::vector<Eigen::AlignedBox3d> boxes(ws.objects.size());
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    g::PartGeometry part = [&] {
      try {
        return PartOf(ws.objects[o]);
      } catch (const tenon::Error& e) {
        throw InvalidInput(ws.objects[o].location, "object " + ws.objects[o].name + ": cannot build its solid: " + e.what());
      }
    }();
    bvhs[o] = MakeBvh(part);
    boxes[o] = part.bounding_box();
    const Eigen::AlignedBox3d& b = boxes[o];
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner = ws.objects[o].world_T_object * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
      lowest = any ? std::min(lowest, corner.z()) : corner.z();
      any = true;
    }
  }
  const double table_gap = std::max(1e-6, 0.5 / robot.unit_mm);  // half a millimetre
  m.bench_top = lowest;
  m.boxes = boxes;
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    m.obstacle_ids[o] = static_cast<int>(o);
    if (carried(static_cast<int>(o))) continue;
    m.obstacles[o] = std::make_unique<fcl::CollisionObjectd>(bvhs[o], step.world_T_object[o]);
    m.obstacles[o]->setUserData(&m.obstacle_ids[o]);
    m.obstacles[o]->computeAABB();
    m.manager->registerObject(m.obstacles[o].get());
  }
  m.manager->setup();
  m.obstacle_ids[ws.objects.size()] = m.n_objects;
  m.table = std::make_unique<fcl::CollisionObjectd>(
      std::make_shared<fcl::Halfspaced>(Eigen::Vector3d::UnitZ(), lowest - table_gap), Pose::Identity());
  m.table->setUserData(&m.obstacle_ids[ws.objects.size()]);

  // The arm: per joint, a capsule along d (z of the previous frame) and one
  // along a (x of this frame), where not zero.
  const kinematics::SerialArm& arm = robot.arm;
  for (int j = 1; j <= arm.Dof(); ++j) {
    const kinematics::DhRow& row = arm.Rows()[static_cast<std::size_t>(j - 1)];
    for (int part = 0; part < 2; ++part) {
      const double len = std::abs(part == 0 ? row.d : row.a);
      if (len < 1e-9) continue;
      Impl::Body b;
      b.kind = Impl::Kind::kLink;
      b.index = j;
      b.length = len;
      b.object = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Capsuled>(robot.link_radius + margin, len));
      b.touches_table = j > 1;
      m.bodies.push_back(std::move(b));
      m.segment_joint.push_back(part);
    }
  }
  // The hand, gripper frame: fingers from the pads `tip` ahead back to the
  // palm; the palm behind them, as wide as the widest opening.
  const Robot::Gripper& gr = robot.gripper;
  const double fw = gr.finger[0], ft = gr.finger[1], fl = gr.finger[2];
  {
    Impl::Body palm;
    palm.kind = Impl::Kind::kPalm;
    palm.index = 0;
    palm.tool_T_body.translation() = Eigen::Vector3d(0, 0, robot.tip - fl - robot.palm / 2);
    palm.object = std::make_unique<fcl::CollisionObjectd>(
        std::make_shared<fcl::Boxd>(std::max(gr.opening.max, step.opening) + 2 * ft + 2 * margin, fw + 2 * margin,
                                    robot.palm + 2 * margin));
    m.bodies.push_back(std::move(palm));
    m.segment_joint.push_back(-1);
    for (int k = 0; k < 2; ++k) {
      Impl::Body f;
      f.kind = Impl::Kind::kFinger;
      f.index = k + 1;
      const double side = k == 0 ? -1 : 1;
      f.tool_T_body.translation() = Eigen::Vector3d(side * (step.opening / 2 + ft / 2), 0, robot.tip - fl / 2);
      f.object = std::make_unique<fcl::CollisionObjectd>(
          std::make_shared<fcl::Boxd>(ft + 2 * margin, fw + 2 * margin, fl + 2 * margin));
      m.bodies.push_back(std::move(f));
      m.segment_joint.push_back(-1);
    }
  }
  m.object_T_body.assign(m.bodies.size(), Pose::Identity());
  for (Impl::Body& b : m.bodies) b.object->setUserData(nullptr);
  // The carried parts at their grasp.
  for (int o : step.carried) {
    Impl::Body h;
    h.kind = Impl::Kind::kHeld;
    h.index = o;
    Pose object_T_body = Pose::Identity();
    if (margin > 0) {
      const Eigen::AlignedBox3d& b = boxes[static_cast<std::size_t>(o)];
      object_T_body.translation() = b.center();
      const Eigen::Vector3d s = b.sizes() + Eigen::Vector3d::Constant(2 * margin);
      h.object = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z()));
    } else {
      h.object = std::make_unique<fcl::CollisionObjectd>(bvhs[static_cast<std::size_t>(o)]);
    }
    h.object->setUserData(nullptr);
    m.bodies.push_back(std::move(h));
    m.segment_joint.push_back(-1);
    m.object_T_body.push_back(object_T_body);
  }
  m.step = step;
  SetGrasp(step.world_T_gripper);

  // Self-collision: which pairs of the robot's own bodies are checked. Two
  // link capsules, or a link and the hand (palm and fingers, one rigid body
  // with the last link), are checked when the segments between them along
  // the chain are together longer than two inflated capsule radii; closer
  // along the chain they always overlap or touch at the joint (the
  // adjacent pairs, and e.g. the PUMA's 20 mm elbow segment between its
  // shoulder offset and its forearm), as MoveIt's setup assistant disables
  // adjacent and always-colliding pairs (I. Sucan and S. Chitta, MoveIt
  // Setup Assistant, "self-collisions" step). A carried part is checked
  // against every link but the last (whose end holds the hand). The hand
  // and what it carries are never checked against each other.
  {
    std::vector<int> links;
    for (std::size_t i = 0; i < m.bodies.size(); ++i)
      if (m.bodies[i].kind == Impl::Kind::kLink) links.push_back(static_cast<int>(i));
    const double apart = 2 * (robot.link_radius + margin);
    // Length of link segments strictly between positions a < b of `links`.
    auto between = [&](std::size_t a, std::size_t b) {
      double sum = 0;
      for (std::size_t k = a + 1; k < b; ++k) sum += m.bodies[static_cast<std::size_t>(links[k])].length;
      return sum;
    };
    const std::size_t n_links = links.size();
    for (std::size_t a = 0; a < n_links; ++a) {
      for (std::size_t b = a + 1; b < n_links; ++b)
        if (between(a, b) > apart) m.self_pairs.push_back({links[a], links[b]});
    }
    for (std::size_t i = 0; i < m.bodies.size(); ++i) {
      const Impl::Kind kind = m.bodies[i].kind;
      if (kind == Impl::Kind::kLink) continue;
      for (std::size_t a = 0; a + 1 < n_links; ++a) {
        const bool check = kind == Impl::Kind::kHeld || between(a, n_links) > apart;
        if (check) m.self_pairs.push_back({links[a], static_cast<int>(i)});
      }
    }
  }
}

void Scene::SetGrasp(const Pose& world_T_gripper) {
  Impl& m = *impl_;
  const Pose tool_T_world = world_T_gripper.inverse();
  m.tool_T_moving = tool_T_world * m.step.world_T_moving_pick;
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    Impl::Body& b = m.bodies[i];
    if (b.kind != Impl::Kind::kHeld) continue;
    b.tool_T_body = tool_T_world * m.step.world_T_object[static_cast<std::size_t>(b.index)] * m.object_T_body[i];
  }
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

namespace {

struct Query {
  int body = 0;
  const std::vector<Contact>* allowed = nullptr;
  const std::vector<bool>* enabled = nullptr;
  std::vector<Contact>* out = nullptr;
  bool first_only = false;
  long* checks = nullptr;
};

bool Allowed(const std::vector<Contact>& allowed, Contact c) {
  return std::find(allowed.begin(), allowed.end(), c) != allowed.end();
}

bool Callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  Query& q = *static_cast<Query*>(data);
  // `a` or `b` is the robot's body (no user data); the other an obstacle.
  fcl::CollisionObjectd* obstacle = a->getUserData() ? a : b;
  if (!obstacle->getUserData()) return false;
  const int id = *static_cast<int*>(obstacle->getUserData());
  if (!(*q.enabled)[static_cast<std::size_t>(id)]) return false;
  const Contact c{q.body, id};
  if (Allowed(*q.allowed, c) || std::find(q.out->begin(), q.out->end(), c) != q.out->end()) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  ++*q.checks;
  if (fcl::collide(a, b, request, result) == 0) return false;
  q.out->push_back(c);
  return q.first_only;
}

}  // namespace

std::vector<Contact> Scene::Collisions(const JointVector& q, const std::vector<Contact>& allowed, bool first_only) const {
  Impl& m = *impl_;
  const kinematics::SerialArm& arm = m.robot->arm;
  const std::vector<Pose> frames = arm.WorldTFrames(q);
  const Pose& world_T_tool = frames.back();
  std::vector<Contact> out;
  Query query;
  query.allowed = &allowed;
  query.enabled = &m.enabled;
  query.out = &out;
  query.first_only = first_only;
  query.checks = &m.checks;
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    Impl::Body& b = m.bodies[i];
    Pose world_T_body;
    if (b.kind == Impl::Kind::kLink) {
      const Pose& prev = frames[static_cast<std::size_t>(b.index - 1)];
      const Pose& here = frames[static_cast<std::size_t>(b.index)];
      const double d = arm.Rows()[static_cast<std::size_t>(b.index - 1)].d;
      const Eigen::Vector3d knee = prev.translation() + prev.linear().col(2) * d;
      world_T_body = m.segment_joint[i] == 0 ? SegmentPose(prev.translation(), knee) : SegmentPose(knee, here.translation());
    } else {
      world_T_body = world_T_tool * b.tool_T_body;
    }
    b.object->setTransform(world_T_body);
    b.object->computeAABB();
    query.body = static_cast<int>(i);
    m.manager->collide(b.object.get(), &query, Callback);
    if (first_only && !out.empty()) return out;
    if (b.touches_table && m.enabled.back()) Callback(b.object.get(), m.table.get(), &query);
    if (first_only && !out.empty()) return out;
  }
  // The arm against itself (every body's pose is set above): the contact's
  // obstacle is -1 - the other body.
  for (const auto& [lo, hi] : m.self_pairs) {
    if (!m.self_collision) break;
    const Contact c{hi, SelfObstacle(lo)};
    if (Allowed(allowed, c)) continue;
    const fcl::CollisionObjectd& a = *m.bodies[static_cast<std::size_t>(lo)].object;
    const fcl::CollisionObjectd& b = *m.bodies[static_cast<std::size_t>(hi)].object;
    if (!a.getAABB().overlap(b.getAABB())) continue;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    ++m.checks;
    if (fcl::collide(&a, &b, request, result) == 0) continue;
    out.push_back(c);
    if (first_only) return out;
  }
  return out;
}

void Scene::SetEnabled(int obstacle, bool enabled) {
  if (obstacle < 0 || obstacle > impl_->n_objects) throw InvalidArgument("Scene::SetEnabled: no obstacle " + std::to_string(obstacle));
  impl_->enabled[static_cast<std::size_t>(obstacle)] = enabled;
}

Pose Scene::MovingAt(const JointVector& q) const { return impl_->robot->arm.WorldTTool(q) * impl_->tool_T_moving; }

std::string Scene::BodyName(int body) const {
  const Impl::Body& b = impl_->bodies[static_cast<std::size_t>(body)];
  switch (b.kind) {
    case Impl::Kind::kLink: return "arm link " + std::to_string(b.index);
    case Impl::Kind::kPalm: return "palm";
    case Impl::Kind::kFinger: return "finger " + std::to_string(b.index);
    case Impl::Kind::kHeld: return impl_->ws->objects[static_cast<std::size_t>(b.index)].name;
  }
  return "body";
}

std::string Scene::ObstacleName(int obstacle) const {
  if (IsSelf(obstacle)) return BodyName(SelfBody(obstacle)) + " (the arm itself)";
  return obstacle >= 0 && obstacle < impl_->n_objects ? impl_->ws->objects[static_cast<std::size_t>(obstacle)].name : "table";
}

int Scene::Obstacles() const { return impl_->n_objects + 1; }
int Scene::SelfPairs() const { return static_cast<int>(impl_->self_pairs.size()); }

void Scene::SetSelfCollision(bool enabled) { impl_->self_collision = enabled; }
int Scene::Bodies() const { return static_cast<int>(impl_->bodies.size()); }
long Scene::Checks() const { return impl_->checks; }
double Scene::BenchTop() const { return impl_->bench_top; }
const Eigen::AlignedBox3d& Scene::SolidBox(int object) const { return impl_->boxes.at(static_cast<std::size_t>(object)); }

}  // namespace tenon::motion
