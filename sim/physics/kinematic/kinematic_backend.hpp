// The kinematic backend: the paper's unicycle model (1) with the law evaluated continuously
// (closed loop), each control period integrated by adaptive Dormand-Prince 5(4).
#pragma once

#include <memory>

#include "sim/physics/backend.hpp"

namespace swarmbox {

/// The paper's model (1), integrated with adaptive Dormand-Prince 5(4) inside each period.
std::unique_ptr<Backend> make_kinematic_backend(const Scenario& scenario);

}  // namespace swarmbox
