#include "analytic/wedge_orbits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "analytic/root_finding.h"
#include "core/parameter_error.h"
#include "core/units.h"

namespace wiper::analytic {

namespace {

// An arccos argument computed from a formula may exceed 1 by rounding at the
// existence limit; clip within this margin, refuse beyond it (theory notes).
constexpr double kArccosMargin = 1e-9;

std::string label_text(OrbitLabel label) {
  return "(n, m) = (" + std::to_string(label.n) + ", " + std::to_string(label.m) + ")";
}

// (6.24), intrinsic: the edge speed that turns the incoming normal speed
// `Vn_in` into the outgoing `Vn_out`.
double sustaining_edge_speed(double Vn_out, double Vn_in, double e) {
  return (Vn_out - e * Vn_in) / (1.0 + e);
}

double wrap_to_pi(double angle) { return std::remainder(angle, 2.0 * kPi); }

struct PhaseCosines {
  double right = 0, left = 0;
};

// cos(phi) at each impact for the edge speeds of `kin`: the right edge's
// intrinsic speed is A omega cos(phi_r), the left's -A omega cos(phi_l)
// (see the motions in wedge_orbits.h). Rotational: S_dot = R mu_dot / alpha
// (6.59); linear: S_dot = s_dot / sin(theta) (6.1).
PhaseCosines phase_cosines(const WedgeModel& model, Actuation actuation,
                           const OrbitKinematics& kin, double amplitude) {
  const double gain = actuation == Actuation::kRotational
                          ? model.alpha() / (kin.R * amplitude * kin.omega_radps)
                          : std::sin(model.theta_rad) / (amplitude * kin.omega_radps);
  return {gain * kin.edge_speed_right, -gain * kin.edge_speed_left};
}

bool arccos_domain(double c) { return std::abs(c) <= 1.0 + kArccosMargin; }
double clipped_acos(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }

// Decelerating branches: the right edge's intrinsic acceleration
// -A omega^2 sin(phi_r) and the left's +A omega^2 sin(phi_l) are negative.
double right_phase(const PhaseCosines& c) { return clipped_acos(c.right); }
double left_phase(const PhaseCosines& c) { return -clipped_acos(c.left); }

// The phase relation behind (6.52), with the branches chosen: the left impact
// happens (2m - 1) rho half-periods after the right one.
double phase_mismatch(const PhaseCosines& c, OrbitLabel label, double rho) {
  return wrap_to_pi(right_phase(c) + (2 * label.m - 1) * rho * kPi - left_phase(c));
}

// acos continued beyond [-1, 1] as a continuous, strictly decreasing function
// (-acosh above 1, pi + acosh below -1), so that the phase relation has no hole
// at the edge of its domain. Only roots inside the domain are orbits: each is
// checked with the true arccos afterwards.
double continued_acos(double c) {
  if (c > 1.0) return -std::acosh(c);
  if (c < -1.0) return kPi + std::acosh(-c);
  return std::acos(c);
}

constexpr int kRhoSamples = 4000;
// The mismatch is an angle wrapped to [-pi, pi]: a jump of more than pi
// between two samples is the wrap, not a crossing.
constexpr double kWrapJump = kPi;
// How closely a root must satisfy the relation. Not 1e-9: at the domain's
// edge acos has infinite slope, and a cosine rounded by 3e-16 off -1 moves the
// phase by sqrt(2 * 3e-16) = 2.6e-8 rad (the square wedge's rho = 1 at its
// limit). 1e-7 rad is still 6e-6 deg of phase.
constexpr double kPhaseTolerance = 1e-7;

double rho_max_of(OrbitLabel label) { return 2.0 * label.n / (2 * label.m - 1); }

// A root of the continued relation is an orbit when both cosines are in the
// arccos domain and the true relation holds there.
bool is_orbit_root(const PhaseCosines& c, OrbitLabel label, double rho) {
  return arccos_domain(c.right) && arccos_domain(c.left) &&
         std::abs(phase_mismatch(c, label, rho)) <= kPhaseTolerance;
}

double solve_rho(const WedgeModel& model, Actuation actuation, OrbitLabel label, double amplitude,
                 double omega) {
  const auto cosines = [&](double rho) {
    return phase_cosines(model, actuation, orbit_kinematics(model, label, omega, rho), amplitude);
  };
  // The phase relation with both branches continued across the domain edge.
  const auto continued_mismatch = [&](double rho) {
    const PhaseCosines c = cosines(rho);
    return wrap_to_pi(continued_acos(c.right) + (2 * label.m - 1) * rho * kPi +
                      continued_acos(c.left));
  };
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const double root :
       sampled_roots(continued_mismatch, 0.0, rho_max_of(label), kRhoSamples, kWrapJump, 1e-15)) {
    if (!is_orbit_root(cosines(root), label, root)) continue;
    if (std::isnan(best) || std::abs(root - 1.0) < std::abs(best - 1.0)) best = root;
  }
  return best;
}

}  // namespace

void OrbitLabel::validate() const {
  require_in_range("m", m, 1, std::numeric_limits<int>::max(), Bound::kClosed, Bound::kClosed);
  require_in_range("n", n, m, std::numeric_limits<int>::max(), Bound::kClosed, Bound::kClosed);
}

const char* to_string(Actuation actuation) {
  return actuation == Actuation::kRotational ? "rotational" : "linear";
}

UnactuatedPeriodOne unactuated_period_one(const WedgeModel& model, double energy) {
  model.validate();
  require_positive("energy", energy, "J/kg");
  const double a = model.alpha(), a2 = a * a, g = model.g_mps2, e = model.restitution;
  UnactuatedPeriodOne orbit;
  const double root = std::sqrt(2.0 * energy / (3.0 + a2));
  orbit.Vn = (1.0 + a2) / a * root;                       // (6.10)
  orbit.R = 2.0 * (1.0 + a2) / (g * (3.0 + a2)) * energy; // (6.11)
  orbit.flight_time_s = 2.0 * a / g * root;               // (6.12)
  orbit.edge_speed = (1.0 - e) / (1.0 + e) * orbit.Vn;    // (6.9)
  return orbit;
}

UnactuatedPeriodTwo unactuated_period_two(const WedgeModel& model, double Vn_right,
                                          double Vn_left) {
  model.validate();
  require_positive("Vn_right", Vn_right, "m/s");
  require_positive("Vn_left", Vn_left, "m/s");
  const double a2 = model.alpha() * model.alpha(), g = model.g_mps2, e = model.restitution;
  if (std::abs(a2 - 1.0) < 1e-12)
    throw ParameterError("theta_deg", "45 deg", "theta != 45 deg",
                         "the square wedge's period-two orbits are set by energy and Vr");
  UnactuatedPeriodTwo orbit;
  orbit.Vn_right = Vn_right;
  orbit.Vn_left = Vn_left;
  orbit.Vr_right = a2 / (a2 - 1.0) * (Vn_right - Vn_left);  // (6.27)
  orbit.Vr_left = -orbit.Vr_right;                          // (6.21)
  orbit.R = a2 * ((1.0 + a2) * (1.0 + a2) * Vn_right * Vn_left -
                  a2 * (Vn_right + Vn_left) * (Vn_right + Vn_left)) /
            (g * (1.0 + a2) * (a2 - 1.0) * (a2 - 1.0));  // (6.28)
  const double denominator = 2.0 * (a2 - 1.0) * (1.0 + a2) * (1.0 + a2);
  orbit.energy_right = a2 * ((a2 * a2 + a2 - 1.0) * Vn_right * Vn_right + a2 * Vn_left * Vn_left -
                             2.0 * Vn_right * Vn_left) / denominator;  // (6.29)
  orbit.energy_left = a2 * ((a2 * a2 + a2 - 1.0) * Vn_left * Vn_left + a2 * Vn_right * Vn_right -
                            2.0 * Vn_right * Vn_left) / denominator;
  orbit.flight_right_s = 2.0 * a2 * (a2 * Vn_right - Vn_left) / (g * (a2 * a2 - 1.0));  // (6.30)
  orbit.flight_left_s = 2.0 * a2 * (a2 * Vn_left - Vn_right) / (g * (a2 * a2 - 1.0));
  orbit.edge_speed_right = sustaining_edge_speed(Vn_right, Vn_left, e);  // (6.24)
  orbit.edge_speed_left = sustaining_edge_speed(Vn_left, Vn_right, e);
  if (!(orbit.R > 0.0) || !(orbit.flight_right_s > 0.0) || !(orbit.flight_left_s > 0.0))
    throw ParameterError("Vn_left / Vn_right", format_number(Vn_left / Vn_right),
                         "a ratio for which (6.28) and (6.30) are positive",
                         "no period-two orbit through these normal velocities");
  return orbit;
}

OrbitKinematics orbit_kinematics(const WedgeModel& model, OrbitLabel label, double omega_radps,
                                 double rho) {
  label.validate();
  require_positive("omega", omega_radps, "rad/s");
  const double rho_max = 2.0 * label.n / (2 * label.m - 1);
  require_in_range("rho", rho, 0.0, rho_max, Bound::kOpen, Bound::kOpen);
  const double a2 = model.alpha() * model.alpha(), g = model.g_mps2, e = model.restitution;
  const double n = label.n, odd = 2 * label.m - 1;
  const double scale = n * kPi * g / omega_radps, x = odd * rho / (2.0 * n);
  const double half_period = kPi / omega_radps;
  OrbitKinematics kin;
  kin.label = label;
  kin.omega_radps = omega_radps;
  kin.rho = rho;
  kin.energy_right = scale * scale / (2.0 * a2) * (x * x * (a2 - 1.0) + 1.0);  // (6.46)
  kin.energy_left = scale * scale / (2.0 * a2) * ((1.0 - x) * (1.0 - x) * (a2 - 1.0) + 1.0);  // (6.47)
  kin.Vn_right = scale * ((a2 - 1.0) * x + 1.0) / a2;  // (6.48)
  kin.Vn_left = scale * ((1.0 - a2) * x + a2) / a2;    // (6.49)
  kin.Vr_right = -kPi * g / omega_radps * (n - odd * rho);  // (6.50)
  kin.Vr_left = -kin.Vr_right;
  kin.R = g * (1.0 + a2) / (4.0 * a2) * half_period * half_period * odd * rho *
          (2.0 * n - odd * rho);  // (6.51)
  kin.flight_right_s = odd * rho * half_period;                      // (6.44)
  kin.flight_left_s = 2.0 * n * half_period - kin.flight_right_s;    // (6.37)
  kin.edge_speed_right = sustaining_edge_speed(kin.Vn_right, kin.Vn_left, e);  // (6.24)
  kin.edge_speed_left = sustaining_edge_speed(kin.Vn_left, kin.Vn_right, e);
  return kin;
}

double minimum_amplitude(const WedgeModel& model, Actuation actuation, OrbitLabel label,
                         double omega_radps, double rho) {
  const OrbitKinematics kin = orbit_kinematics(model, label, omega_radps, rho);
  // The cosines scale as 1 / A: at A = 1 they are the amplitudes at which each
  // reaches 1 ((6.58) for the rotational period-one orbit).
  const PhaseCosines c = phase_cosines(model, actuation, kin, 1.0);
  return std::max(std::abs(c.right), std::abs(c.left));
}

namespace {

// The smallest amplitude at which `rho` satisfies the phase relation, or
// +infinity. The cosines scale as 1 / A, so with u = 1 / A the relation is
// acos(c_r u) + (2m - 1) rho pi + acos(c_l u) = 0 (mod 2 pi), defined for
// u in (0, u_edge], u_edge = 1 / A_edge(rho); its largest root in u, the edge
// itself included in the bracket, is the answer.
double smallest_amplitude_at(const WedgeModel& model, Actuation actuation, OrbitLabel label,
                             double omega_radps, double rho) {
  const PhaseCosines unit =
      phase_cosines(model, actuation, orbit_kinematics(model, label, omega_radps, rho), 1.0);
  const double u_edge = 1.0 / std::max(std::abs(unit.right), std::abs(unit.left));
  const auto relation = [&](double u) {
    return phase_mismatch({unit.right * u, unit.left * u}, label, rho);
  };
  // The edge itself may be the root (the square wedge's rho = 1 satisfies the
  // relation at every amplitude).
  if (std::abs(relation(u_edge)) <= kPhaseTolerance) return 1.0 / u_edge;
  constexpr int kSamples = 64;
  const std::vector<double> roots =
      sampled_roots(relation, 0.0, u_edge, kSamples, kWrapJump, 1e-15 * u_edge, false);
  for (auto root = roots.rbegin(); root != roots.rend(); ++root) {
    if (*root > 0.0 && std::abs(relation(*root)) <= kPhaseTolerance) return 1.0 / *root;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

std::optional<ExistenceLimit> phase_relation_existence_limit(const WedgeModel& model,
                                                             Actuation actuation, OrbitLabel label,
                                                             double omega_radps) {
  model.validate();
  label.validate();
  // The limit is the minimum over rho of the smallest amplitude that rho
  // admits: on the domain's edge (A = A_edge(rho)) or at a fold of the roots.
  const double rho_max = rho_max_of(label);
  const auto amplitude_at = [&](double rho) {
    return smallest_amplitude_at(model, actuation, label, omega_radps, rho);
  };
  int best = -1;
  double best_amplitude = std::numeric_limits<double>::infinity();
  for (int i = 1; i < kRhoSamples; ++i) {
    const double amplitude = amplitude_at(rho_max * i / kRhoSamples);
    if (amplitude < best_amplitude) {
      best_amplitude = amplitude;
      best = i;
    }
  }
  if (best < 0) return std::nullopt;
  // Golden section between the grid neighbours of the best sample.
  double a = rho_max * (best - 1) / kRhoSamples, b = rho_max * (best + 1) / kRhoSamples;
  if (best == 1) a = 0.5 * rho_max / kRhoSamples;
  if (best == kRhoSamples - 1) b = rho_max * (kRhoSamples - 0.5) / kRhoSamples;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = amplitude_at(c), fd = amplitude_at(d);
  for (int i = 0; i < 100 && b - a > 1e-14; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = amplitude_at(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = amplitude_at(d);
    }
  }
  ExistenceLimit limit{best_amplitude, rho_max * best / kRhoSamples};
  for (const double rho : {c, d}) {
    const double amplitude = amplitude_at(rho);
    if (amplitude < limit.amplitude) limit = {amplitude, rho};
  }
  return limit;
}

SinusoidalOrbit sinusoidal_orbit(const WedgeModel& model, Actuation actuation, OrbitLabel label,
                                 double amplitude, double omega_radps, std::optional<double> rho) {
  model.validate();
  label.validate();
  const bool rotational = actuation == Actuation::kRotational;
  const std::string amplitude_name = rotational ? "amplitude_deg" : "amplitude_m";
  const double amplitude_shown = rotational ? rad_to_deg(amplitude) : amplitude;
  const std::string unit = rotational ? "deg" : "m";
  require_positive(amplitude_name, amplitude_shown, unit);
  if (!rho) {
    if (label.is_period_one()) {
      rho = 1.0;
    } else {
      const double solved = solve_rho(model, actuation, label, amplitude, omega_radps);
      if (std::isnan(solved))
        throw ParameterError(amplitude_name, format_number(amplitude_shown) + " " + unit,
                             "an amplitude at which the phase relation (6.52) has a solution",
                             "no " + label_text(label) + " orbit on the decelerating branches");
      rho = solved;
    }
  }
  SinusoidalOrbit orbit;
  orbit.actuation = actuation;
  orbit.amplitude = amplitude;
  orbit.kinematics = orbit_kinematics(model, label, omega_radps, *rho);
  const PhaseCosines c = phase_cosines(model, actuation, orbit.kinematics, amplitude);
  if (!arccos_domain(c.right) || !arccos_domain(c.left)) {
    const double minimum = amplitude * std::max(std::abs(c.right), std::abs(c.left));
    throw ParameterError(amplitude_name, format_number(amplitude_shown) + " " + unit,
                         ">= " + format_number(rotational ? rad_to_deg(minimum) : minimum) + " " +
                             unit,
                         "below the physical minimum of (6.58): no " + label_text(label) +
                             " orbit");
  }
  orbit.phase_right_rad = right_phase(c);
  orbit.phase_left_rad = left_phase(c);
  const double mismatch = phase_mismatch(c, label, *rho);
  if (std::abs(mismatch) > kPhaseTolerance)
    throw ParameterError("rho", format_number(*rho),
                         "a value satisfying the phase relation (6.52)",
                         "phase mismatch " + format_number(mismatch) + " rad");
  return orbit;
}

WedgeMapState orbit_state_right(const SinusoidalOrbit& orbit) {
  const OrbitKinematics& kin = orbit.kinematics;
  return {orbit.phase_right_rad / kin.omega_radps, Edge::kRight, kin.Vr_right, kin.Vn_right, kin.R};
}

WedgeMapState orbit_state_left(const SinusoidalOrbit& orbit) {
  const OrbitKinematics& kin = orbit.kinematics;
  return {orbit.phase_right_rad / kin.omega_radps + kin.flight_right_s, Edge::kLeft, kin.Vr_left,
          kin.Vn_left, kin.R};
}

}  // namespace wiper::analytic
