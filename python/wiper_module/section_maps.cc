#include "wiper_module/section_maps.h"

#include "analytic/ball_exact.h"
#include "analytic/ball_map.h"
#include "analytic/motion.h"
#include "analytic/planar_orbit.h"
#include "analytic/planar_projection.h"
#include "analytic/return_map.h"
#include "analytic/wedge_orbits.h"

namespace wiper::python {

namespace {

using namespace analytic;

class BallSectionMap final : public SectionMap {
 public:
  explicit BallSectionMap(const ModelParameters& parameters)
      : model_(parameters.ball_model()),
        exact_(parameters.kind == ModelKind::kBall),
        paddle_(parameters.amplitude(), parameters.omega_radps) {}
  int dimension() const override { return 3; }
  std::optional<Eigen::VectorXd> apply(const Eigen::VectorXd& x,
                                       std::string& reason) const override {
    const BallState state{x[0], x[1], x[2]};
    const BallStep step =
        exact_ ? step_ball_exact(model_, paddle_, state) : step_ball_map(model_, paddle_, state);
    if (step.event != BallEvent::kImpact) {
      reason = std::string("the ball stopped bouncing: ") + to_string(step.event);
      return std::nullopt;
    }
    return Eigen::Vector3d(step.next.t_s, step.next.s_m, step.next.v_mps);
  }

 private:
  BallModel model_;
  bool exact_;
  SinusoidalMotion paddle_;
};

SinusoidalOrbit orbit_of(const ModelParameters& parameters, const WedgeModel& model) {
  const Actuation actuation =
      parameters.kind == ModelKind::kLinear ? Actuation::kLinear : Actuation::kRotational;
  return sinusoidal_orbit(model, actuation, parameters.label(), parameters.amplitude(),
                          parameters.omega_radps, parameters.rho);
}

class WedgeSectionMap final : public SectionMap {
 public:
  WedgeSectionMap(const WedgeModel& model, const SinusoidalOrbit& orbit)
      : map_(model, orbit, orbit_return_steps(orbit)) {}
  int dimension() const override { return 4; }
  std::optional<Eigen::VectorXd> apply(const Eigen::VectorXd& x,
                                       std::string& reason) const override {
    const OrbitReturnMap::Result result = map_.apply(x);
    if (result.status != MapStatus::kOk) {
      reason = std::string("the puck left the map's domain: ") + to_string(result.status);
      return std::nullopt;
    }
    return Eigen::VectorXd(result.x);
  }

 private:
  OrbitReturnMap map_;
};

class PlanarSectionMap final : public SectionMap {
 public:
  PlanarSectionMap(const PlanarModel& model, const SinusoidalOrbit& orbit) : map_(model, orbit) {}
  int dimension() const override { return 4; }
  std::optional<Eigen::VectorXd> apply(const Eigen::VectorXd& x,
                                       std::string& reason) const override {
    const PlanarReturnMap::Result result = map_.apply(x);
    if (!result.ok) {
      reason = "the puck left the exact planar model: " + result.reason;
      return std::nullopt;
    }
    return Eigen::VectorXd(result.x);
  }

 private:
  PlanarReturnMap map_;
};

}  // namespace

std::unique_ptr<SectionMap> section_map(const ModelParameters& parameters) {
  if (is_ball(parameters.kind)) return std::make_unique<BallSectionMap>(parameters);
  if (parameters.kind == ModelKind::kPlanar) {
    const PlanarModel model = parameters.planar_model();
    return std::make_unique<PlanarSectionMap>(model, orbit_of(parameters, wedge_model_of(model)));
  }
  const WedgeModel model = parameters.wedge_model();
  return std::make_unique<WedgeSectionMap>(model, orbit_of(parameters, model));
}

}  // namespace wiper::python
