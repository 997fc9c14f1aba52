#pragma once
// The state of the juggled object (puck, disc or ball) at one instant, in the
// frame of the plant's snapshots (docs/recording.md): the table plane for the
// wedges, x = 0 and y the height on the paddle's axis for the ball.

#include <Eigen/Core>

namespace wiper {

struct ObjectState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the centre [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  double spin_radps = 0;  // about the table normal, counter-clockwise; 0 for objects that do not turn
};

}  // namespace wiper
