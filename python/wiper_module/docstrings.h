#pragma once
// The module's docstrings: what each function returns, in which coordinates,
// and the thesis equations behind it (the model keywords are appended from
// keywords.h, with the defaults the program uses).

namespace wiper::python {

inline constexpr const char* kModuleDoc = R"(The analytic models of R. Ronsse's thesis on impact juggling, from Python.

The bouncing ball (exact model (3.4)-(3.6) and the small-amplitude map), the
wedge-billiard maps B (6.3) and B~ (6.60), and the exact planar model of Wiper
(5.1)-(5.2): fixed points, Jacobians, eigenvalues, one-step maps and
iterations. Each function takes a model name and the keywords of
`wiper analytic` (see fixed_point.__doc__), and gives the same doubles as
`wiper analytic ... --json`; arrays are float64 numpy arrays. A value a model
refuses raises ValueError with the program's message.
)";

inline constexpr const char* kFixedPointDoc = R"(The fixed point of the orbit that the keywords name, its characteristic
quantities, the Jacobian of its return map, the eigenvalues and the verdict:
`wiper analytic fixed-point --json` as a dict.

  "command"      "analytic fixed-point"
  "parameters"   {name: value}: the model's resolved parameters (theta_deg, e,
                 g_mps2, n, m, omega_radps, amplitude_deg or amplitude_m, ...)
  "quantities"   {name: {"value", "unit", "equation"}} in the program's order,
                 e.g. rho (6.44)/(6.52), |Vn| after right impact (6.48), R
                 (6.51), impact phases (6.53)/(6.58); Gamma (3.7), the stable
                 window (3.17), gamma_stat (4.20) for the ball
  "eigenvalues"  complex128 array, by decreasing modulus; "moduli" their moduli
  "spectral_radius", "verdict" ("stable", "marginal" or "unstable")
  "fixed_point"  float64 array: ball, ball-map: (t_s, s_m, v_mps) after the
                 impact of the period-n orbit (3.7); rotational, linear,
                 planar: the right impact in the coordinates of (6.63),
                 (omega/g Vr, omega/g Vn, omega^2/(pi g) R, omega t - phi_right);
                 planar: the exact model's own fixed point, Newton on P(x) - x
  "jacobian"     float64 array whose eigenvalues those are: ball, ball-map:
                 one step in the scaled coordinates of (4.1), ((omega/g) dv,
                 omega dt); rotational, linear: the return map of B~ (6.60) or
                 B (6.3) (one step for a symmetric period-one orbit, two
                 otherwise; (6.63)-(6.66)); planar: that of the exact model;
                 all by central differences.

)";

inline constexpr const char* kIterateDoc = R"(The model iterated from its orbit's perturbed fixed point (every scaled
coordinate offset by perturbation times the state's size), as
`wiper analytic iterate --json` reports it, with the impacts it writes to
impacts.csv:

  "parameters"   {"model", "returns", "perturbation"}
  "quantities"   {name: {"value", "unit", "equation"}}: returns computed,
                 impacts per return, initial and final error, the observed
                 contraction per return beside the spectral radius of the
                 linearisation, and the planar model's steady figures
  "outcome"      "completed" or "lost"; "reason" says why (empty if completed)
  "impacts"      {column: array}, the columns of impacts.csv: int64 counts,
                 float64 numbers (NaN for an empty cell), str names.

returns in [1, 1e8], perturbation in [0, 0.5].

)";

inline constexpr const char* kReturnMapDoc = R"(One return of the model's map from the point x of its section (the
coordinates of fixed_point()["fixed_point"]):
  ball, ball-map: x = (t_s, s_m, v_mps) after an impact -> after the next:
      exact flight (3.4) and Newton's impact (3.5), or the small-amplitude map
      t' = t + 2 v / g, v' = e v + (1 + e) sdot(t'), paddle s = A sin(omega t) (3.7);
  rotational, linear: x in (6.63) after a right impact -> the next right
      impact of the orbit's pattern: one step of B~ (6.60) or B (6.3) for a
      symmetric period-one orbit, two otherwise, the edges on the orbit's
      sinusoidal motions (6.62);
  planar: the same coordinates through the exact planar model (5.1)-(5.2).
Raises wiper.LostError when the puck or ball leaves the model.

)";

inline constexpr const char* kIterateMapDoc = R"(count (at most 1e6) returns of return_map() from x:
{"states": array of shape (k + 1, d), x first, "completed": k == count,
"reason": why it stopped early ("" if it did not)}.

)";

inline constexpr const char* kMapStepDoc = R"(One impact of the wedge map B (6.3) (model 'linear': flight (6.2), impact rule
(6.1)) or B~ (6.60) (model 'rotational': impact rule (6.59) on the rotated edge),
the edges on the sinusoidal motions (6.62) of the orbit the keywords name.

state = (t_s, Vr, Vn, R) after an impact on `edge` ("right" or "left"), in the
edge's intrinsic scaled variables of Section 6.2: Vr = v_r / cos(theta) along
the edge away from the vertex, Vn = v_n / sin(theta) leaving it, R = r /
cos(theta) [m/s, m/s, m]. Returns {"state": the state after the next impact,
"edge": the edge it is on}; raises wiper.LostError when the puck leaves the
map's domain (stuck, same edge, below the vertex). orbit_states() gives the
orbit's own states.

)";

inline constexpr const char* kOrbitStatesDoc = R"(The orbit's impact states (t_s, Vr, Vn, R), as map_step() takes them:
{"right": after the right impact at t = phi_right / omega, "left": after the
left one a flight (6.44) later}, from the kinematics (6.46)-(6.51) and the
phases (6.53)/(6.58) (rotational) or (6.24) (linear).

)";

inline constexpr const char* kEigenvaluesDoc = R"(The spectral verdict on a square matrix, as fixed_point() gives it:
{"eigenvalues": complex128 array by decreasing modulus, "moduli",
"spectral_radius", "verdict"}: "stable" when every eigenvalue lies strictly
inside the unit circle, "marginal" on it (within 1e-6), "unstable" outside.
)";

}  // namespace wiper::python
