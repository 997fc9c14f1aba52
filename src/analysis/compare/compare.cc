#include "analysis/compare/compare.h"

#include <cmath>

#include "analysis/compare/commanded_motion.h"
#include "analysis/compare/orbit_coordinates.h"
#include "analysis/compare/return_map_shots.h"
#include "analytic/planar_projection.h"
#include "analytic/return_map.h"
#include "physics/physics_plant.h"

namespace wiper::compare {

namespace {

// The last right impact after which the log still holds three flights: the
// shots from it, perturbed, stay within the recorded commands.
std::optional<std::size_t> reference_impact(const std::vector<ImpactRecord>& records,
                                            const CommandLog& log, double flight_s) {
  for (std::size_t i = records.size(); i-- > 0;)
    if (records[i].truth.arm == index_of(Edge::kRight) && i + 1 < records.size() &&
        records[i].truth.t_s + 3 * flight_s < log.last_s())
      return i;
  return std::nullopt;
}

double shot_error(const ReturnMapShot& shot, const Eigen::Vector4d& x, const Eigen::Vector4d& next) {
  const ShotResult r = shot(x);
  return r.ok ? (r.x - next).cwiseAbs().maxCoeff() : NAN;
}

// Newton starts from the physics' own state at the reference impact (on a
// converged run, the fixed point to the run's precision) or from the map's
// fixed point, whichever the shot maps closer to itself (an unstable orbit's
// run has left the orbit by its end).
Eigen::Vector4d newton_start(const ReturnMapShot& shot, const Eigen::Vector4d& state,
                             const Eigen::Vector4d& analytic) {
  const auto residual = [&](const Eigen::Vector4d& x) {
    const ShotResult r = shot(x);
    return r.ok ? (r.x - x).cwiseAbs().maxCoeff() : INFINITY;
  };
  return residual(analytic) < residual(state) ? analytic : state;
}

JacobianComparison compare_jacobians(const CompareSetup& setup, const SinusoidOrbit& orbit,
                                     const CommandLog& log, const PredictionModels& models,
                                     const ImpactRecord& reference,
                                     const ImpactRecord& next, const FitOptions& fit) {
  const OrbitCoordinates coordinates(models.planar, orbit);
  JacobianComparison out;
  out.reference_t_s = reference.truth.t_s;
  const analytic::WedgeModel wedge = analytic::wedge_model_of(models.planar);
  const analytic::OrbitReturnMap map(wedge, orbit.orbit, 1);
  out.analytic_fixed_point = map.fixed_point();
  out.analytic_jacobian = map.jacobian();
  out.analytic = analytic::orbit_spectrum(wedge, orbit.orbit);
  ShotContext context;
  context.plant = setup.plant;
  context.log = &log;
  context.planar = models.planar;
  context.motions = models.motions;
  context.coordinates = &coordinates;
  context.edge = Edge::kRight;
  context.t_near_s = reference.truth.t_s;
  context.spin_radps = reference.after.spin_radps;
  const Eigen::Vector4d state =
      coordinates.of({reference.truth.t_s, reference.after.position, reference.after.velocity, Edge::kRight},
                     Edge::kRight);
  const Eigen::Vector4d image = coordinates.of(
      {next.truth.t_s, next.after.position, next.after.velocity, static_cast<Edge>(next.truth.arm)},
      static_cast<Edge>(next.truth.arm));
  out.physics_shot_error = shot_error(physics_shot(context), state, image);
  out.planar_shot_error = shot_error(planar_shot(context), state, image);
  out.physics = fit_return_map(physics_shot(context), newton_start(physics_shot(context), state, out.analytic_fixed_point), fit);
  out.planar = fit_return_map(planar_shot(context), newton_start(planar_shot(context), state, out.analytic_fixed_point), fit);
  return out;
}

}  // namespace

CompareResult run_compare(const CompareSetup& setup, const CompareOptions& options) {
  CompareResult out;
  out.name = setup.name;
  out.physics_mode = setup.plant.model.mode == physics::PhysicsMode::kIdeal ? "ideal" : "full";
  out.orbit = setup.orbit;
  if (!setup.orbit) out.notes.push_back(setup.orbit_note);

  physics::PhysicsPlant plant(setup.plant);
  CommandLog log;
  CommandRecordingPlant recording(plant, log);
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  const auto controller = registry.create(setup.controller, PlantKind::kWiper);
  sensors::ImpactSensor sensor(setup.sensor, 2);
  out.loop = closed_loop::run_closed_loop(recording, *controller, sensor, setup.controller_constants, setup.loop);
  out.records = plant.impact_records();
  if (log.empty()) {
    out.notes.push_back("the run gave no command: nothing to compare");
    return out;
  }

  const CommandedMotion right(log, index_of(Edge::kRight), setup.loop.tick_s);
  const CommandedMotion left(log, index_of(Edge::kLeft), setup.loop.tick_s);
  PredictionModels models;
  models.planar = planar_model_of(setup.plant.model);
  models.wedge = analytic::wedge_model_of(models.planar);
  models.motions = {&right, &left};
  out.impacts = compare_impacts(models, out.records);
  out.planar_errors = planar_statistics(out.impacts, out.records);
  out.map_errors = map_statistics(out.impacts, out.records);
  out.steady = steady_state(out.records, models.planar, setup.orbit);
  if (out.steady) {
    out.planar_steady_errors = planar_statistics(out.impacts, out.records, out.steady->first_k);
    out.map_steady_errors = map_statistics(out.impacts, out.records, out.steady->first_k);
  } else {
    out.notes.push_back("fewer than 8 impacts: no steady state");
  }

  if (!options.jacobian) return out;
  if (!setup.orbit) {
    out.notes.push_back("no Jacobian: it is estimated around the sinusoid's orbit");
    return out;
  }
  const auto reference = reference_impact(out.records, log, setup.orbit->orbit.kinematics.flight_right_s);
  if (!reference) {
    out.notes.push_back("no Jacobian: no right impact with three flights of commands after it");
    return out;
  }
  out.jacobian = compare_jacobians(setup, *setup.orbit, log, models, out.records[*reference],
                                   out.records[*reference + 1], options.fit);
  if (!out.jacobian->physics.ok) out.notes.push_back("physics Jacobian: " + out.jacobian->physics.reason);
  if (!out.jacobian->planar.ok) out.notes.push_back("exact-planar Jacobian: " + out.jacobian->planar.reason);
  return out;
}

}  // namespace wiper::compare
