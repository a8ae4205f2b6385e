// Input checks of Problem and SolverOptions: every path raises
// InvalidArgument (the project's tenon::InvalidArgument) whose message names the place.

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "tenon/solver/invalid_argument.hpp"
#include "tenon/solver/problem.hpp"
#include "tenon/solver/solve.hpp"
#include "tenon/solver/solver_options.hpp"

namespace tenon::solver {
namespace {

using kinematics::Axis;
using kinematics::Plane;
using kinematics::Pose;

// Runs `f`, expects InvalidArgument, and returns its message.
template <typename F>
std::string MessageOf(F&& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    const tenon::Error& base = e;  // one family with every Tenon error
    return base.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}

class ProblemTest : public ::testing::Test {
 protected:
  void SetUp() override {
    a_ = problem_.AddBody("block", Pose::Identity(), true);
    b_ = problem_.AddBody("peg", Pose::Identity());
  }
  Relation Against(const std::string& label) const {
    Relation r;
    r.kind = Predicate::kAgainst;
    r.arguments = {Entity::MakePlane(b_, Plane{}), Entity::MakePlane(a_, Plane{})};
    r.label = label;
    return r;
  }
  Problem problem_;
  int a_ = -1;
  int b_ = -1;
};

TEST_F(ProblemTest, AddRelationReturnsIndicesInOrderAndNormalisesDirections) {
  Relation r = Against("first");
  r.arguments[0].direction = Eigen::Vector3d(0, 0, 5);
  EXPECT_EQ(problem_.AddRelation(r), 0);
  EXPECT_EQ(problem_.AddRelation(Against("second")), 1);
  EXPECT_NEAR(problem_.relations()[0].arguments[0].direction.norm(), 1.0, 1e-15);
}

TEST_F(ProblemTest, EmptyLabelIsFilledWithIndexAndPredicate) {
  problem_.AddRelation(Against(""));
  EXPECT_EQ(problem_.relations()[0].label, "relation #0 (against)");
}

TEST_F(ProblemTest, NanInEntityRaisesNamingTheLabel) {
  Relation r = Against("collar on top");
  r.arguments[1].point.x() = std::numeric_limits<double>::quiet_NaN();
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("collar on top"), std::string::npos) << m;
  EXPECT_NE(m.find("argument 2"), std::string::npos) << m;
  EXPECT_NE(m.find("non-finite"), std::string::npos) << m;
  EXPECT_TRUE(problem_.relations().empty());
}

TEST_F(ProblemTest, NanInDirectionRaises) {
  Relation r = Against("nan normal");
  r.arguments[0].direction.z() = std::numeric_limits<double>::infinity();
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("nan normal"), std::string::npos) << m;
  EXPECT_NE(m.find("direction has a non-finite"), std::string::npos) << m;
}

TEST_F(ProblemTest, ZeroDirectionRaisesNamingTheLabel) {
  Relation r;
  r.kind = Predicate::kOpposed;
  r.arguments = {Entity::MakeAxis(b_, Axis{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
                 Entity::MakeAxis(a_, Axis{})};
  r.label = "peg in hole";
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("peg in hole"), std::string::npos) << m;
  EXPECT_NE(m.find("direction is zero"), std::string::npos) << m;
}

TEST_F(ProblemTest, RelationBetweenABodyAndItselfRaises) {
  Relation r = Against("self");
  r.arguments[1].body = b_;
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("'self'"), std::string::npos) << m;
  EXPECT_NE(m.find("same body 'peg'"), std::string::npos) << m;
}

TEST_F(ProblemTest, ColinearPointOnTheAxisBodyRaises) {
  Relation r;
  r.kind = Predicate::kColinear;
  r.arguments = {Entity::MakePoint(b_, Eigen::Vector3d::Zero()), Entity::MakePoint(a_, Eigen::Vector3d::Zero()),
                 Entity::MakeAxis(a_, Axis{})};
  r.label = "three on a line";
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("three on a line"), std::string::npos) << m;
  EXPECT_NE(m.find("point 2 and the axis"), std::string::npos) << m;
}

TEST_F(ProblemTest, WrongArgumentCountRaises) {
  Relation r = Against("lonely");
  r.arguments.pop_back();
  std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("lonely"), std::string::npos) << m;
  EXPECT_NE(m.find("takes 2 arguments, found 1"), std::string::npos) << m;
  r.kind = Predicate::kColinear;
  r.arguments = {Entity::MakePoint(b_, Eigen::Vector3d::Zero()), Entity::MakeAxis(a_, Axis{})};
  m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("takes 3 arguments, found 2"), std::string::npos) << m;
}

TEST_F(ProblemTest, WrongEntityKindRaises) {
  Relation r = Against("axis for plane");
  r.arguments[0] = Entity::MakeAxis(b_, Axis{});
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("axis for plane"), std::string::npos) << m;
  EXPECT_NE(m.find("expects a plane here, found axis"), std::string::npos) << m;
}

TEST_F(ProblemTest, UnknownBodyRaises) {
  Relation r = Against("ghost");
  r.arguments[0].body = 7;
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("unknown body index 7"), std::string::npos) << m;
}

TEST_F(ProblemTest, ThreadWidthMustBePositive) {
  Relation r;
  r.kind = Predicate::kEngaged;
  r.arguments = {Entity::MakeThread(b_, Axis{}, 0.0), Entity::MakeThread(a_, Axis{}, 1.0)};
  r.label = "screw";
  const std::string m = MessageOf([&] { problem_.AddRelation(r); });
  EXPECT_NE(m.find("screw"), std::string::npos) << m;
  EXPECT_NE(m.find("thread width"), std::string::npos) << m;
}

TEST_F(ProblemTest, OffsetAndValueOnlyWhereThePredicateTakesThem) {
  Relation r;
  r.kind = Predicate::kOpposed;
  r.arguments = {Entity::MakeAxis(b_, Axis{}), Entity::MakeAxis(a_, Axis{})};
  r.offset = 1.0;
  r.label = "offset opposed";
  EXPECT_NE(MessageOf([&] { problem_.AddRelation(r); }).find("takes no offset"), std::string::npos);
  r.offset.reset();
  r.value = 1.0;
  EXPECT_NE(MessageOf([&] { problem_.AddRelation(r); }).find("takes no value"), std::string::npos);
  Relation d;
  d.kind = Predicate::kDistance;
  d.arguments = {Entity::MakePoint(b_, Eigen::Vector3d::Zero()), Entity::MakePoint(a_, Eigen::Vector3d::Zero())};
  d.label = "gap";
  EXPECT_NE(MessageOf([&] { problem_.AddRelation(d); }).find("distance needs a value"), std::string::npos);
  d.value = -1.0;
  EXPECT_NE(MessageOf([&] { problem_.AddRelation(d); }).find("finite number >= 0"), std::string::npos);
  d.value = 2.0;
  EXPECT_EQ(problem_.AddRelation(d), 0);
}

TEST(Problem, BodyChecks) {
  Problem p;
  p.AddBody("a", Pose::Identity());
  EXPECT_NE(MessageOf([&] { p.AddBody("a", Pose::Identity()); }).find("already exists"), std::string::npos);
  EXPECT_NE(MessageOf([&] { p.AddBody("", Pose::Identity()); }).find("name is empty"), std::string::npos);
  Pose sheared = Pose::Identity();
  sheared.matrix()(0, 1) = 0.5;
  EXPECT_NE(MessageOf([&] { p.AddBody("b", sheared); }).find("not rigid"), std::string::npos);
  Pose nan = Pose::Identity();
  nan.matrix()(0, 3) = std::nan("");
  EXPECT_NE(MessageOf([&] { p.AddBody("c", nan); }).find("non-finite"), std::string::npos);
  EXPECT_EQ(p.FindBody("a"), 0);
  EXPECT_EQ(p.FindBody("zzz"), -1);
}

TEST(Predicate, NamesRoundTrip) {
  for (const char* name : {"opposed", "aligned", "parallel", "perpendicular", "coincident", "colinear", "on-line",
                           "on-plane", "coplanar", "against", "engaged", "distance"}) {
    const auto kind = kinematics::ParsePredicate(name);
    ASSERT_TRUE(kind.has_value()) << name;
    EXPECT_EQ(kinematics::ToString(*kind), name);
  }
  EXPECT_FALSE(kinematics::ParsePredicate("glued").has_value());
}

TEST(SolverOptions, BadOptionsRaiseNamingTheOption) {
  auto message = [](auto mutate) {
    SolverOptions o;
    mutate(o);
    return MessageOf([&] { o.Validate(); });
  };
  EXPECT_NE(message([](SolverOptions& o) { o.max_iterations = 0; }).find("max_iterations"), std::string::npos);
  EXPECT_NE(message([](SolverOptions& o) { o.num_starts = 0; }).find("num_starts"), std::string::npos);
  EXPECT_NE(message([](SolverOptions& o) { o.residual_tolerance = 0.0; }).find("residual_tolerance"),
            std::string::npos);
  EXPECT_NE(message([](SolverOptions& o) { o.rank_tolerance = std::nan(""); }).find("rank_tolerance"),
            std::string::npos);
  EXPECT_NE(message([](SolverOptions& o) { o.alternative = -1; }).find("alternative"), std::string::npos);
  EXPECT_NE(message([](SolverOptions& o) { o.max_dense_columns = 0; }).find("max_dense_columns"),
            std::string::npos);
  EXPECT_EQ(message([](SolverOptions&) {}), "<no exception>");
}

TEST(SolverOptions, SolveValidatesOptions) {
  Problem p;
  SolverOptions o;
  o.num_starts = -3;
  EXPECT_THROW(Solve(p, o), tenon::InvalidArgument);
}

}  // namespace
}  // namespace tenon::solver
