// One robot's samples at a time, read cache-friendly from the sample-major Recording.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "sim/recording/recording.hpp"

namespace swarmbox::render {

/// Calls fn(robot, samples) for robots 0 .. robot_count-1, `samples` in time order. Walking one
/// robot through a sample-major recording strides robot_count x sizeof(RobotSample) per
/// sample and misses the cache every time (10,000 robots: 720 kB strides); copying blocks of
/// robots walks memory forwards instead.
template <class Fn>
void for_each_robot_series(const Recording& recording, Fn&& fn) {
  constexpr int kBlock = 64;
  std::vector<std::vector<RobotSample>> block(kBlock);
  for (int first = 0; first < recording.robot_count; first += kBlock) {
    const int count = std::min(kBlock, recording.robot_count - first);
    for (int j = 0; j < count; ++j) {
      block[static_cast<std::size_t>(j)].clear();
      block[static_cast<std::size_t>(j)].reserve(
          static_cast<std::size_t>(recording.sample_count()));
    }
    for (int k = 0; k < recording.sample_count(); ++k) {
      const RobotSample* row = &recording.at(k, first);
      for (int j = 0; j < count; ++j) block[static_cast<std::size_t>(j)].push_back(row[j]);
    }
    for (int j = 0; j < count; ++j)
      fn(first + j, std::span<const RobotSample>(block[static_cast<std::size_t>(j)]));
  }
}

}  // namespace swarmbox::render
