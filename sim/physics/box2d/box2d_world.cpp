#include "sim/physics/box2d/box2d_world.hpp"

#include <cassert>
#include <cmath>
#include <mutex>
#include <numbers>
#include <span>

#include <box2d/b2_timer.h>

#include "sim/physics/box2d/box2d_convert.hpp"

// Box2D 2.4.1 times its own phases for b2World::GetProfile() with b2Timer (gettimeofday) several
// times per island per step: with thousands of robots, each its own island, that was ~13 % of a
// run's samples (perf), all inside the single-threaded step. swarmbox never reads the profile, so
// these definitions replace the library's (its calls go through the PLT, and the executable's
// definitions come first): no clock is read, GetProfile() reports zeros, and nothing the
// simulation computes changes. Defined here, in the file every box2d run links, so the linker
// always takes them.
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const {
  return 0.0f;
}

namespace swarmbox {

namespace {

/// Surface friction of every fixture (sliding along a wall or another robot), 1.
constexpr float kSurfaceFriction = 0.3f;

b2PolygonShape polygon_shape(const ConvexPiece& piece, const b2Vec2& origin) {
  b2Vec2 points[kMaxPieceVertices];
  for (int i = 0; i < piece.vertex_count; ++i)
    points[i] = to_b2(piece.vertices[static_cast<std::size_t>(i)]) - origin;
  b2PolygonShape shape;
  shape.Set(points, piece.vertex_count);
  return shape;
}

}  // namespace

void ContactCounter::BeginContact(b2Contact* contact) {
  const bool a_robot = contact->GetFixtureA()->GetFilterData().categoryBits == kRobotCategory;
  const bool b_robot = contact->GetFixtureB()->GetFilterData().categoryBits == kRobotCategory;
  if (a_robot && b_robot)
    ++robot_contacts;
  else if (a_robot || b_robot)
    ++obstacle_contacts;
}

Box2dWorld::Box2dWorld(const Scenario& scenario) {
  box2d_warm_up();  // before any world of this process steps, on whichever thread comes first
  // The loader (or check_scenario, for a scenario built in code) has refused everything that
  // cannot be built or that overlaps at the start; here that is an internal invariant.
  assert(shape_problems(scenario).empty());
  pieces_ = scenario_pieces(scenario);
  assert(start_overlaps(scenario, pieces_).empty());

  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetContactListener(&contacts_);

  // Static bodies: one per obstacle (or wall), one fixture per convex piece. Each body sits at
  // its first piece's centre so fixture coordinates stay small (float precision).
  b2FixtureDef obstacle_fixture;
  obstacle_fixture.friction = kSurfaceFriction;
  obstacle_fixture.restitution = 0.0f;
  obstacle_fixture.filter.categoryBits = kObstacleCategory;
  obstacle_fixture.filter.maskBits = kRobotCategory;
  b2Body* body = nullptr;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const ConvexPiece& piece = pieces_[i];
    const bool same_body =
        i > 0 && piece.wall == Wall::none && pieces_[i - 1].obstacle == piece.obstacle;
    if (!same_body) {
      b2BodyDef def;
      def.type = b2_staticBody;
      def.position = to_b2(piece.center);
      body = world_->CreateBody(&def);
    }
    const b2Vec2 origin = body->GetPosition();
    if (piece.kind == ConvexPiece::Kind::circle) {
      b2CircleShape shape;
      shape.m_p = to_b2(piece.center) - origin;
      shape.m_radius = static_cast<float>(piece.radius);
      obstacle_fixture.shape = &shape;
      body->CreateFixture(&obstacle_fixture);
    } else {
      const b2PolygonShape shape = polygon_shape(piece, origin);
      obstacle_fixture.shape = &shape;
      body->CreateFixture(&obstacle_fixture);
    }
  }

  // Robots: dynamic bodies whose fixture density gives the robot model's mass (each robot's
  // own with robots.groups).
  b2FixtureDef robot_fixture;
  robot_fixture.friction = kSurfaceFriction;
  robot_fixture.restitution = 0.0f;
  robot_fixture.filter.categoryBits = kRobotCategory;
  robot_fixture.filter.maskBits = kRobotCategory | kObstacleCategory;
  robots_.reserve(scenario.poses.size());
  const RobotModel* shaped = nullptr;  // the model the shapes below are of
  b2CircleShape circle;
  b2PolygonShape footprint;
  for (std::size_t i = 0; i < scenario.poses.size(); ++i) {
    const RobotModel& model = scenario.robot_model(static_cast<int>(i));
    if (&model != shaped) {
      shaped = &model;
      circle.m_radius = static_cast<float>(model.radius);
      double area = std::numbers::pi * model.radius * model.radius;
      if (!model.footprint.empty()) {
        const ConvexPiece local = robot_footprint(model, Pose{});
        footprint = polygon_shape(local, b2Vec2(0.0f, 0.0f));
        area = polygon_area(
            std::span(local.vertices.data(), static_cast<std::size_t>(local.vertex_count)));
      }
      robot_fixture.shape = model.footprint.empty() ? static_cast<const b2Shape*>(&circle)
                                                    : static_cast<const b2Shape*>(&footprint);
      robot_fixture.density = static_cast<float>(model.mass / area);
    }
    const Pose& pose = scenario.poses[i];
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(static_cast<float>(pose.x), static_cast<float>(pose.y));
    def.angle = static_cast<float>(pose.theta);
    def.userData.pointer = static_cast<std::uintptr_t>(i + 1);
    b2Body* robot = world_->CreateBody(&def);
    robot_fixture.userData.pointer = static_cast<std::uintptr_t>(i + 1);
    robot->CreateFixture(&robot_fixture);
    robots_.push_back(robot);
  }
}

Box2dWorld::~Box2dWorld() = default;

void Box2dWorld::step(double h) {
  world_->Step(static_cast<float>(h), kVelocityIterations, kPositionIterations);
}

void box2d_warm_up() {
  static std::once_flag once;
  std::call_once(once, [] {
    b2World world(b2Vec2(0.0f, 0.0f));
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* ground = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(1.0f, 1.0f);
    ground->CreateFixture(&box, 0.0f);
    def.type = b2_dynamicBody;
    b2CircleShape circle;
    circle.m_radius = 0.5f;
    for (float x : {0.9f, 1.6f}) {  // overlaps the box and the other circle
      def.position.Set(x, 0.0f);
      world.CreateBody(&def)->CreateFixture(&circle, 1.0f);
    }
    world.Step(0.01f, kVelocityIterations, kPositionIterations);
  });
}

}  // namespace swarmbox
