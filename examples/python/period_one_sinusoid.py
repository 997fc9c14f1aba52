"""Chapter 6's open-loop law for Wiper: each arm a sinusoid (6.62) whose
offset makes mu = 0 at the impacts of the period-one orbit, with the impact
phase phi* of (6.58) computed from the ESTIMATED e and theta.

    right  mu_r(t) =  A (sin(omega t + phi0) - sin(phi_r))
    left   mu_l(t) = -A (sin(omega t + phi0) - sin(phi_l))
    (6.58) phi_r = arccos((1 - e)/(1 + e) 2 alpha / (A (2m - 1) pi)),
           alpha = tan(theta),  phi_l = phi_r + (2m - 1) pi

The built-in `sinusoidal` controller computes the same law on Wiper
(src/controllers/sinusoidal.cc); the arithmetic here is written in its order,
so that the two give the same impacts, bit for bit.
"""
import math

from wiper_control import Command, Controller, Parameter, clamp_to_range


class PeriodOneSinusoid(Controller):
    plants = ("wiper",)
    parameters = [
        Parameter("amplitude_deg", 9.0, 0.0, 45.0, "deg", "the amplitude A of (6.62)"),
        Parameter("omega_radps", 2.0 * math.pi, 0.01, 200.0, "rad/s", "the angular frequency omega"),
        Parameter("m", 1.0, 1.0, 20.0, "", "the period-one orbit n = 2m - 1 of (6.58)"),
        Parameter("phase_rad", 0.0, -2.0 * math.pi, 2.0 * math.pi, "rad", "the phase offset phi0"),
    ]

    def reset(self, constants, t0):
        self.constants = constants
        A = self.amplitude_deg * math.pi / 180.0
        e, alpha, eta = constants.restitution, math.tan(constants.theta_rad), 2.0 * self.m - 1.0
        cosine = (1.0 - e) / (1.0 + e) * 2.0 * alpha / (A * eta * math.pi)  # (6.58)
        if not cosine <= 1.0:
            raise ValueError(f"amplitude_deg {self.amplitude_deg} is below the orbit's minimum "
                             f"(the arccos argument of (6.58) is {cosine})")
        phi_r = math.acos(cosine)
        phi_l = phi_r + eta * math.pi
        self.waves = [(A, math.sin(phi_r), 1.0), (A, math.sin(phi_l), -1.0)]  # (6.62)

    def on_tick(self, arms):
        w, phase = self.omega_radps, self.omega_radps * arms.t_s + self.phase_rad
        p, v, a = zip(*[(s * A * (math.sin(phase) - off), s * A * w * math.cos(phase),
                         -s * A * w * w * math.sin(phase)) for A, off, s in self.waves])
        return clamp_to_range(Command(p, v, a), self.constants)
