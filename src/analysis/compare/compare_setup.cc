#include "analysis/compare/compare_setup.h"

#include <cmath>

#include "analytic/planar_dynamics.h"
#include "analytic/planar_projection.h"
#include "closed_loop/first_command.h"
#include "core/parameter_error.h"
#include "core/units.h"
#include "runner/plant_builder.h"

namespace wiper::compare {

namespace {

using scenario::Scenario;

// The sinusoid's arm motions in the physics' time (controllers/sinusoidal.cc):
// right A (sin(w t + phi0) - sin phi_r), left -A (sin(w t + phi0) - sin phi_l).
struct OrbitMotions {
  explicit OrbitMotions(const SinusoidOrbit& o)
      : right(o.orbit.amplitude, o.orbit.kinematics.omega_radps, o.phase_offset_rad,
              -o.orbit.amplitude * std::sin(o.orbit.phase_right_rad)),
        left(-o.orbit.amplitude, o.orbit.kinematics.omega_radps, o.phase_offset_rad,
             o.orbit.amplitude * std::sin(o.orbit.phase_left_rad)) {}
  analytic::SinusoidalMotion right, left;
  analytic::EdgeMotions motions() const { return {&right, &left}; }
};

}  // namespace

double SinusoidOrbit::impact_phase(Edge edge) const {
  return edge == Edge::kRight ? orbit.phase_right_rad : orbit.phase_left_rad;
}

analytic::PlanarModel planar_model_of(const physics::PhysicsModel& m) {
  analytic::PlanarModel planar;
  planar.geometry = {m.theta_rad, m.pivot_separation_m, m.arm.length_m, m.puck.radius_m};
  planar.restitution = m.contact.restitution;
  planar.g_mps2 = m.plane_gravity_mps2();
  return planar;
}

std::optional<SinusoidOrbit> sinusoid_orbit(const analytic::PlanarModel& model,
                                            const controllers::ControllerSpec& spec,
                                            const PlantConstants& estimates, std::string& note) {
  if (spec.name != "sinusoidal" || !spec.plugin_path.empty()) {
    note = "the controller is not the open-loop sinusoid: no orbit to compare with";
    return std::nullopt;
  }
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  const controllers::ParameterValues values =
      controllers::validate_parameters(spec.name, registry.find(spec.name)->parameters, spec.parameters);
  // The sinusoid places its offsets with the constants it is told; the true
  // orbit is the analytic one only when they are the plant's.
  if (std::abs(estimates.restitution - model.restitution) > 1e-12 ||
      std::abs(estimates.theta_rad - model.geometry.theta_rad) > 1e-12) {
    note = "the controller's estimates of e or theta differ from the plant's: its sinusoid is not (6.62)'s orbit";
    return std::nullopt;
  }
  if (values.is_symbol("phase_rad")) {
    note = "phase_rad = impact_at_t0 puts the orbit's impact at the start: give a numeric phase";
    return std::nullopt;
  }
  const int m = static_cast<int>(values.number("m"));
  SinusoidOrbit out;
  try {
    out.orbit = analytic::sinusoidal_orbit(analytic::wedge_model_of(model), analytic::Actuation::kRotational,
                                           {2 * m - 1, m}, deg_to_rad(values.number("amplitude_deg")),
                                           values.number("omega_radps"));
  } catch (const ParameterError& error) {
    note = std::string("no period-one orbit: ").append(error.what());
    return std::nullopt;
  }
  out.phase_offset_rad = values.number("phase_rad");
  return out;
}

void start_on_orbit(CompareSetup& setup, const SinusoidOrbit& orbit, double perturbation) {
  const analytic::PlanarModel model = planar_model_of(setup.plant.model);
  const double w = orbit.orbit.kinematics.omega_radps, t0 = setup.plant.t0_s;
  // The orbit's last impact at least a microsecond before t0, on either edge.
  analytic::WedgeMapState state;
  state.t_s = -INFINITY;
  for (const Edge edge : {Edge::kRight, Edge::kLeft}) {
    const double first = (orbit.impact_phase(edge) - orbit.phase_offset_rad) / w;
    const double period = 2.0 * kPi / w;
    const double t = first + std::floor((t0 - 1e-6 - first) / period) * period;
    if (t > state.t_s) {
      state = edge == Edge::kRight ? analytic::orbit_state_right(orbit.orbit)
                                   : analytic::orbit_state_left(orbit.orbit);
      state.t_s = t;
    }
  }
  state.Vn *= 1.0 + perturbation;
  state.R *= 1.0 + perturbation;
  const OrbitMotions arms(orbit);
  const analytic::PlanarState impact = analytic::to_planar_state(model.geometry, arms.motions(), state);
  const analytic::PlanarState flown = analytic::ballistic(model, impact, t0);
  setup.plant.puck = {flown.position, flown.velocity, 0.0};
}

void start_arms_on_first_command(CompareSetup& setup) {
  controllers::ControllerRegistry registry;
  controllers::register_builtin_controllers(registry);
  const auto controller = registry.create(setup.controller, PlantKind::kWiper);
  const ArmCommand first = closed_loop::first_command(*controller, setup.controller_constants, setup.plant.t0_s);
  for (std::size_t i = 0; i < 2; ++i) setup.plant.arms[i] = {first.arms[i].position, first.arms[i].velocity};
}

CompareSetup compare_setup(const Scenario& s) {
  if (s.plant.kind != PlantKind::kWiper || s.plant.backend != scenario::Backend::kPhysics)
    throw ParameterError("plant.backend", std::string(to_string(s.plant.backend)) + " (" + to_string(s.plant.kind) + ")",
                         "physics, for the wiper plant", "compare runs the physics plant against the analytic models");
  if (s.sensor.kind != scenario::SensorKind::kContact)
    throw ParameterError("sensor.kind", to_string(s.sensor.kind), "contact",
                         "compare drives both plants with the same contact-event sensor");
  CompareSetup setup;
  setup.name = s.name;
  setup.plant.model = runner::physics_model(s);
  setup.plant.t0_s = 0.0;
  setup.plant.arm_min_rad = s.plant.arm_min;
  setup.plant.arm_max_rad = s.plant.arm_max;
  setup.controller = scenario::controller_spec(s);
  setup.controller_constants = scenario::controller_constants(s);
  setup.sensor = s.sensor.contact;
  setup.loop.tick_s = s.controller.tick_s;
  setup.loop.duration_s = s.stop.duration_s.value_or(1e9);
  setup.loop.max_impacts = static_cast<int>(s.stop.impacts.value_or(1000000000LL));
  setup.orbit = sinusoid_orbit(planar_model_of(setup.plant.model), setup.controller,
                               setup.controller_constants, setup.orbit_note);
  if (s.initial.kind == scenario::InitialKind::kOrbit) {
    if (!setup.orbit)
      throw ParameterError("initial.orbit", "an orbit start", "initial.throw", setup.orbit_note);
    if (s.initial.n != setup.orbit->orbit.kinematics.label.n || s.initial.m != setup.orbit->orbit.kinematics.label.m)
      throw ParameterError("initial.orbit", "(n, m) = (" + std::to_string(s.initial.n) + ", " + std::to_string(s.initial.m) + ")",
                           "the controller's period-one orbit (2m - 1, m) with its m");
    start_on_orbit(setup, *setup.orbit, s.initial.perturbation);
  } else {
    if (s.initial.position_m.size() != 2 || s.initial.velocity_mps.size() != 2)
      throw ParameterError("initial.throw", "not a planar throw", "position_m and velocity_mps as [x, y]");
    setup.plant.puck.position = {s.initial.position_m[0], s.initial.position_m[1]};
    setup.plant.puck.velocity = {s.initial.velocity_mps[0], s.initial.velocity_mps[1]};
  }
  start_arms_on_first_command(setup);
  return setup;
}

}  // namespace wiper::compare
