// Box2dWorld: the zero-gravity top-down b2World of one run and everything in it — static bodies
// for the obstacles and arena walls (from sim/geometry's convex pieces), one dynamic body per
// robot, and the contact listener that counts robot-robot and robot-obstacle begin-contacts.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_geometry.hpp"

namespace swarmbox {

/// Fixture category bits: robots collide with robots and obstacles, obstacles with robots only.
inline constexpr std::uint16_t kRobotCategory = 0x0001;
inline constexpr std::uint16_t kObstacleCategory = 0x0002;

/// Box2D solver iterations per world step.
inline constexpr int kVelocityIterations = 8;
inline constexpr int kPositionIterations = 3;

/// Counts begin-contacts, telling robots from obstacles by fixture category bits.
class ContactCounter : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override;
  std::int64_t robot_contacts = 0;     ///< robot-robot
  std::int64_t obstacle_contacts = 0;  ///< robot-obstacle or robot-wall
};

class Box2dWorld {
 public:
  /// Builds the world of a valid scenario: one the loader returned, or one check_scenario
  /// accepts (a bad model or obstacle, or robots overlapping at the start, are asserted away).
  explicit Box2dWorld(const Scenario& scenario);
  ~Box2dWorld();
  Box2dWorld(const Box2dWorld&) = delete;
  Box2dWorld& operator=(const Box2dWorld&) = delete;

  /// One world step of h seconds (8 velocity / 3 position iterations).
  void step(double h);

  b2World& world() { return *world_; }
  b2Body* robot(int i) const { return robots_[static_cast<std::size_t>(i)]; }
  const std::vector<b2Body*>& robots() const { return robots_; }
  /// The obstacle and wall pieces the static bodies were made of (the sensor's geometry).
  const std::vector<ConvexPiece>& pieces() const { return pieces_; }
  const ContactCounter& contacts() const { return contacts_; }

 private:
  std::vector<ConvexPiece> pieces_;
  ContactCounter contacts_;  // declared before world_: the world points at it
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> robots_;
};

/// Box2D 2.4.1 registers its contact types lazily on the first steps of the first world. This
/// steps a throw-away world once per process (std::call_once, so concurrent callers wait for
/// it); every Box2dWorld calls it before it is built, so worker threads never race on it.
void box2d_warm_up();

}  // namespace swarmbox
