#pragma once
// Measurements on rendered images, for the image tests: the pixels of one
// colour class inside a viewport, their centroid, and the direction of their
// principal axis (a line fit by the pixels' covariance).

#include <cmath>
#include <numbers>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "render/camera.h"
#include "render/image.h"

namespace wiper::test {

using PixelTest = std::function<bool(render::Rgb)>;

// The centres of the pixels of `viewport` that pass `test`.
inline std::vector<Eigen::Vector2d> pixels_where(const render::Image& image, const render::Viewport& viewport,
                                                 const PixelTest& test) {
  std::vector<Eigen::Vector2d> found;
  for (int y = viewport.y; y < viewport.y + viewport.height; ++y)
    for (int x = viewport.x; x < viewport.x + viewport.width; ++x)
      if (test(image.at(x, y))) found.emplace_back(x + 0.5, y + 0.5);
  return found;
}

inline Eigen::Vector2d centroid(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) sum += p;
  return points.empty() ? Eigen::Vector2d(NAN, NAN) : Eigen::Vector2d(sum / static_cast<double>(points.size()));
}

// The angle [rad] of the points' principal axis, counter-clockwise from the
// image's x axis as seen (image y points down, so it is negated), in (-pi/2, pi/2].
inline double principal_angle(const std::vector<Eigen::Vector2d>& points) {
  const Eigen::Vector2d c = centroid(points);
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) covariance += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  const Eigen::Vector2d axis = solver.eigenvectors().col(1);  // the largest eigenvalue's
  double angle = std::atan2(-axis.y(), axis.x());
  if (angle <= -std::numbers::pi / 2) angle += std::numbers::pi;
  if (angle > std::numbers::pi / 2) angle -= std::numbers::pi;
  return angle;
}

// The difference of two line directions, in [0, pi/2].
inline double line_angle_difference(double a, double b) {
  double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

// The colour classes of render/palette.h, after shading and anti-aliasing.
inline bool is_puck(render::Rgb c) { return c.r > 140 && c.r - c.b > 110 && c.b < 90; }      // red body or yellow mark
inline bool is_mark(render::Rgb c) { return c.r > 170 && c.g > 150 && c.b < 90; }           // yellow
inline bool is_ghost(render::Rgb c) { return c.b - c.r > 60 && c.b > 120; }                   // translucent blue
inline bool is_right_arm(render::Rgb c) { return c.g - std::max(c.r, c.b) > 45; }            // green
inline bool is_left_arm(render::Rgb c) { return c.r - c.g > 45 && c.b - c.g > 70; }          // purple

}  // namespace wiper::test
