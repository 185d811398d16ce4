// The one place where Box2D's float vectors meet swarmbox's Eigen doubles. Box2D types never
// leave sim/; everything outside sees doubles.
#pragma once

#include <box2d/box2d.h>

#include <Eigen/Core>

namespace swarmbox {

inline b2Vec2 to_b2(const Eigen::Vector2d& v) {
  return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y()));
}

inline Eigen::Vector2d to_eigen(const b2Vec2& v) {
  return Eigen::Vector2d(static_cast<double>(v.x), static_cast<double>(v.y));
}

}  // namespace swarmbox
