#include "sim/physics/backend.hpp"

#include "sim/physics/box2d/box2d_backend.hpp"
#include "sim/physics/kinematic/kinematic_backend.hpp"

namespace swarmbox {

std::unique_ptr<Backend> make_backend(const Scenario& scenario) {
  switch (scenario.physics) {
    case Physics::box2d:
      return make_box2d_backend(scenario);
    case Physics::kinematic:
      return make_kinematic_backend(scenario);
  }
  return nullptr;
}

}  // namespace swarmbox
