// The paper's initial conditions (Section III-A), built in code so the law and backend tests do
// not depend on the YAML loader.
#pragma once

#include <numbers>
#include <string_view>

#include "sim/scenario/scenario.hpp"

namespace swarmbox::testing {

/// `law`: a registered law name ("rendezvous", "formation", "formation_travel", "invariant").
inline Scenario paper_scenario(std::string_view law, double duration) {
  Scenario s;
  s.name = "paper-test";
  s.physics = Physics::kinematic;
  s.duration = duration;
  s.dt = 0.01;
  s.record.every = 0.05;
  constexpr double pi = std::numbers::pi;
  s.poses = {{-10, 12, pi / 4}, {12, -12, -pi / 2}, {10, 8, 2 * pi / 3}, {-1, -15, pi}};
  s.controller.set_law(law);  // its parameters at their defaults (u_d = theta_d = 0)
  // The paper's forms, as the shipped scenarios/paper files pin them: the printed angles
  // (docs/reproduction.md #9), the curvature-keeping wheel saturation (#10) and each wheel's
  // force clipped on its own (#13).
  if (s.controller.parameters.has("form")) s.controller.parameters.set_choice("form", "printed");
  s.model.saturation = WheelSaturation::curvature;
  s.model.traction = Traction::independent;
  s.controller.c = 8.0;
  s.graph.kind = GraphKind::complete;
  return s;
}

/// Fig. 2: rendezvous (6), complete graph, atan2 bearing.
inline Scenario fig2() {
  return paper_scenario("rendezvous", 10.0);
}

/// Fig. 3: formation travel (11) on the ring, c = 8, u_d = 0.5, theta_d = pi/4.
inline Scenario fig3() {
  Scenario s = paper_scenario("formation_travel", 40.0);
  s.graph.kind = GraphKind::ring;
  s.controller.parameters.set("u_d", 0.5);
  s.controller.parameters.set("theta_d", std::numbers::pi / 4);
  return s;
}

/// Fig. 5: invariant law (13), cyclic sensing (ring), c = 1.
inline Scenario fig5() {
  Scenario s = paper_scenario("invariant", 60.0);
  s.graph.kind = GraphKind::ring;
  s.controller.c = 1.0;
  return s;
}

}  // namespace swarmbox::testing
