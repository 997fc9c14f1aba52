#pragma once
// Periodic orbits of the exact planar model (planar_model.h, (5.1)-(5.2))
// driven by the sinusoidal arms of a B~ orbit (wedge_orbits.h): the same
// actuation, mu_e(t) = +-A (sin(omega t) - sin(phi_e)), with the impact found
// where the arm really is instead of on the fixed wedge.
//
// The section is the post-impact state on the right arm, in the coordinates of
// (6.63) that OrbitReturnMap uses for B~ (return_map.h):
//   x = (omega/g Vr, omega/g Vn, omega^2/(pi g) R, omega t - phi_right),
// the state projected on the nominal wedge by planar_projection.h. A point x of
// the section is a puck on the arm's actual line at that instant
// (to_planar_state), so the four numbers are the whole state. One return is one
// impact for a symmetric period-one orbit (the left arm's motion is the right
// one's mirror half a pattern later), two otherwise, as for B~.
//
// The exact fixed point is found by Newton's method on P(x) - x, started from
// B~'s fixed point; its Jacobian gives the eigenvalues and the verdict. The
// Jacobian is in closed form by default: the section's lift, the flights and
// the saltation matrices of the impacts (planar_saltation.h), and the
// projection, multiplied along the return. Central differences of P remain as
// the independent check (and the fallback to compare against).

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "analytic/jacobian.h"
#include "analytic/planar_dynamics.h"
#include "analytic/planar_model.h"
#include "analytic/return_map.h"
#include "analytic/wedge_orbits.h"

namespace wiper::analytic {

// How the return map's Jacobian is computed.
enum class PlanarJacobian {
  kSaltation,    // closed form through the impacts: one return, exact to rounding
  kDifferences,  // central differences: eight more returns, error ~ 1e-7 relative
};
const char* to_string(PlanarJacobian method);

class PlanarReturnMap {
 public:
  // The arms follow `map_orbit`'s motions (its actuation must be rotational).
  PlanarReturnMap(const PlanarModel& model, const SinusoidalOrbit& map_orbit,
                  const PlanarSearch& search = {});
  PlanarReturnMap(const PlanarReturnMap&) = delete;
  PlanarReturnMap& operator=(const PlanarReturnMap&) = delete;

  struct Result {
    bool ok = false;
    Eigen::Vector4d x = Eigen::Vector4d::Zero();
    std::string reason;  // why not, when !ok (the puck was lost, grazed, stuck)
  };
  Result apply(const Eigen::Vector4d& x) const;

  // One return from x with its impacts: `start` is x lifted to the plane, and
  // `impacts` the events met (the last one not an impact when !result.ok).
  struct Trace {
    Eigen::Vector4d x = Eigen::Vector4d::Zero();  // where the return starts
    Result result;
    PlanarState start;
    std::vector<PlanarEvent> impacts;
  };
  Trace trace(const Eigen::Vector4d& x) const;

  // dP/dx at x by `method`; NaN entries when the return (or, for differences,
  // a perturbed return) fails.
  Eigen::Matrix4d jacobian(const Eigen::Vector4d& x,
                           PlanarJacobian method = PlanarJacobian::kSaltation,
                           double relative_step = 1e-6) const;
  // Central differences of P at x, steps relative to scale().
  Eigen::Matrix4d difference_jacobian(const Eigen::Vector4d& x, double relative_step = 1e-6) const;
  // The closed form: D(projection) Q_k S_k Phi_k ... S_1 Phi_1 D(lift).
  Eigen::Matrix4d saltation_jacobian(const Eigen::Vector4d& x) const;
  Eigen::Matrix4d saltation_jacobian(const Trace& trace) const;

  Eigen::Vector4d map_fixed_point() const { return map_.fixed_point(); }
  // The orbit's own size in these coordinates: residuals and steps are relative to it.
  double scale() const;
  int steps() const { return map_.steps(); }
  const OrbitReturnMap& map() const { return map_; }
  const PlanarModel& model() const { return model_; }

 private:
  PlanarModel model_;
  OrbitReturnMap map_;
  PlanarSearch search_;
  double shift_s_;  // the time advance of one return (as for B~)
  double omega_;    // the arms' frequency, which scales the section's coordinates
};

// Where and when the exact orbit through the section point x meets the arms
// over one return: its right impact (x itself) and the next, on the left arm,
// beside B~'s impacts of the same orbit label, in the return map's time.
struct PlanarOrbitImpacts {
  double time_s[2] = {0, 0};      // right, left: the exact impact instants
  double map_time_s[2] = {0, 0};  // B~'s
  double contact_m[2] = {0, 0};   // the contact point's distance from the arm's pivot
  double pattern_s = 0;  // from a right impact to the next right one (as for B~)
};
// nullopt when the return from x fails.
std::optional<PlanarOrbitImpacts> planar_orbit_impacts(const PlanarReturnMap& map,
                                                       const SinusoidalOrbit& map_orbit,
                                                       const Eigen::Vector4d& x);

struct PlanarNewtonSettings {
  int max_iterations = 30;
  double residual_tolerance = 1e-10;  // |P(x) - x| / scale at convergence
  PlanarJacobian jacobian = PlanarJacobian::kSaltation;
  double jacobian_step = 1e-6;        // relative central-difference step (kDifferences)
};

struct PlanarFixedPoint {
  Eigen::Vector4d x = Eigen::Vector4d::Zero();      // the exact model's fixed point
  Eigen::Vector4d map_x = Eigen::Vector4d::Zero();  // B~'s, same coordinates
  Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
  Spectrum spectrum;
  int iterations = 0;  // Newton steps of the last solve
  double residual = 0;  // |P(x) - x| / scale
  int steps = 1;        // impacts per return
  // The amplitudes the solve was continued through (rad), the requested one
  // last; empty when Newton converged from B~'s fixed point directly.
  std::vector<double> continuation;
};

// Newton from `start` (section coordinates). nullopt when it does not converge;
// `failure` (if given) then says why.
std::optional<PlanarFixedPoint> planar_newton(const PlanarReturnMap& map,
                                              const Eigen::Vector4d& start,
                                              const PlanarNewtonSettings& settings = {},
                                              std::string* failure = nullptr);

// The exact fixed point of the orbit (label, amplitude) whose arms follow B~'s
// orbit at that amplitude. Newton first from B~'s fixed point; if that fails,
// continued in the amplitude: from the largest amplitude between B~'s existence
// limit and the request at which it converges, up to the request, each solve
// started from the last one's offset to B~. Throws ParameterError naming the
// amplitude (and what was tried) when B~'s orbit does not exist or no solve
// converges.
PlanarFixedPoint planar_fixed_point(const PlanarModel& model, OrbitLabel label,
                                    double amplitude_rad, double omega_radps,
                                    std::optional<double> rho = std::nullopt,
                                    const PlanarNewtonSettings& settings = {});

}  // namespace wiper::analytic
