// The kinematic backend: the paper's unicycle model (1), with the law evaluated continuously
// (closed loop: adaptive Dormand-Prince 5(4) or Runge-Kutta 4 inside each period) or sampled
// (each period's command held and the unicycle moved exactly along its arc).
#pragma once

#include <memory>

#include "sim/physics/backend.hpp"

namespace swarmbox {

/// The paper's model (1), integrated as `kinematic.integrator` says.
std::unique_ptr<Backend> make_kinematic_backend(const Scenario& scenario);

/// Moves a unicycle pose (x, y, theta) exactly over dt with (u, omega) held: along the circular
/// arc of radius u / omega, or the straight line as omega -> 0 (a series there, no 0/0).
void unicycle_arc(double& x, double& y, double& theta, double u, double omega, double dt);

}  // namespace swarmbox
