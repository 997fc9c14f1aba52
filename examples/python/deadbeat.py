"""The blind deadbeat law of Chapter 4 (4.15) for the bouncing ball, written
as a Python controller: a feedback law that sees only the measured impact
times and the paddle's own sensor.

After each impact k the observer (4.14) estimates the ball's post-impact
velocity v_hat[k] from the last two impact times and the paddle's measured
motion; the paddle then follows the quadratic (4.7) that meets the ball at
the reference position s_rho at the time t_u (4.5) with the rate (4.6), so
that the ball leaves with the reference velocity v_rho.

This is the arithmetic of wiper's built-in `deadbeat` (src/controllers/
ball_axis.cc, ball_observer.cc, ball_fallback.cc), in the same order, so that
a run gives the built-in's impacts to the last bit (deadbeat_builtin.yaml is
its twin): the acquisition by the open-loop sinusoid (3.7) with a toss when
no impact comes for two flights, the acceptance window around each predicted
impact, a false detection superseded by a nearer one, a missed impact assumed
to have happened as planned, the fault after three rejections or three
assumed impacts in a row, and the guard that never starts a plan above the
ball. One reference segment (s_rho, v_rho) and no observer noise (4.24).
"""

import bisect
import collections
import ctypes
import ctypes.util
import math

from wiper_control import Command, Controller, Parameter, clamp_to_range

# Python's math.hypot is its own algorithm; the built-in calls the C
# library's hypot, so this law calls it too.
_libm = ctypes.CDLL(ctypes.util.find_library("m"))
_libm.hypot.restype = ctypes.c_double
_libm.hypot.argtypes = (ctypes.c_double, ctypes.c_double)

GUARD_MARGIN_M = 1e-3  # a new plan must lie this far below the cautious ball
FAULT_COUNT = 3  # rejections or assumed impacts in a row
MIN_FLIGHT_FRACTION = 0.05  # shorter flights are chatter or double reports
MIN_APPROACH_FRACTION = 0.1  # slowest approach planned, fraction of v_rho
ASSUMED_TOLERANCE = 0.3  # an assumed impact's velocity, relative error allowed
CAUTIOUS_FRACTION = 0.25  # of the estimated separation speed, for the guard
TRACE_CAPACITY = 4096  # ticks of the paddle's measured motion kept
QUIET_FLIGHTS = 2.0  # no impact for this many flights: toss
UP_ACCELERATION, DOWN_ACCELERATION = 2.0, -3.0  # of the toss, in g
LAUNCH_FRACTION = 0.5  # of the reference velocity g T / 2 (3.8)


def clamp(x, lo, hi):
    """std::clamp: lo when x < lo, hi when hi < x, else x (NaN stays NaN)."""
    return lo if x < lo else hi if hi < x else x


class Quadratic:
    """A setpoint path: position + velocity tau + acceleration tau^2 / 2."""

    def __init__(self, t0_s=0.0, position=0.0, velocity=0.0, acceleration=0.0):
        self.t0_s, self.position, self.velocity, self.acceleration = t0_s, position, velocity, acceleration

    def at(self, t_s):
        tau = t_s - self.t0_s
        a = self.acceleration
        return (self.position + self.velocity * tau + 0.5 * a * tau * tau, self.velocity + a * tau, a)


class HolmesSinusoid:
    """The open-loop period-one sinusoid (3.7) with the impact phase (3.17)."""

    @staticmethod
    def period_one(e, g, flight_s, center_m, t_start_s):
        s = HolmesSinusoid()
        s.center_m, s.t_start_s = center_m, t_start_s
        s.omega_radps = 2.0 * math.pi / flight_s  # n = 1: v* = pi g / omega, flight 2 v*/g (3.8)
        c = math.pi * (1.0 - e) / (1.0 + e)  # Gamma cos(phi*) (3.17)
        d = (1.0 + e * e) / ((1.0 + e) * (1.0 + e))  # Gamma sin(phi*) = -gamma_stat / g
        s.phase_rad = math.atan2(d, c)
        s.amplitude_m = _libm.hypot(c, d) * g / (s.omega_radps * s.omega_radps)
        return s

    def at(self, t_s):
        phase = self.omega_radps * (t_s - self.t_start_s) - math.pi / 2.0
        w, A = self.omega_radps, self.amplitude_m
        return (self.center_m + A * (math.sin(phase) - math.sin(self.phase_rad)),
                A * w * math.cos(phase), -A * w * w * math.sin(phase))


class Fallback:
    """Acquisition: the sinusoid (3.7), and a toss when no impact comes for
    two flights (the ball may rest on the paddle)."""

    def start(self, e, g, flight_s, center_m, t_s, arm_position_m):
        self.e, self.g, self.flight_s = e, g, flight_s
        self.sinusoid = HolmesSinusoid.period_one(e, g, flight_s, center_m, t_s)
        trough = self.sinusoid.at(t_s)[0]
        if math.isfinite(arm_position_m) and arm_position_m < trough:
            center_m -= trough - arm_position_m
            self.sinusoid.center_m = center_m
        self.center_m = center_m
        self.last_event_s = t_s
        self.tossing = False

    def start_toss(self, t_s):
        position, velocity, _ = self.sinusoid.at(t_s)
        launch = LAUNCH_FRACTION * self.g * self.flight_s / 2.0
        up, down = UP_ACCELERATION * self.g, DOWN_ACCELERATION * self.g
        v0 = min(velocity, launch)
        self.up = Quadratic(t_s, position, v0, up)
        self.switch_s = t_s + (launch - v0) / up
        release = self.up.at(self.switch_s)
        self.down = Quadratic(self.switch_s, release[0], release[1], down)
        self.end_s = self.switch_s + release[1] / -down
        self.tossing = True

    def at(self, t_s):
        if self.tossing and t_s >= self.end_s:  # the toss is over: the sinusoid again, from its trough
            self.tossing = False
            self.sinusoid = HolmesSinusoid.period_one(self.e, self.g, self.flight_s, self.center_m, t_s)
            self.last_event_s = t_s
        if not self.tossing and t_s - self.last_event_s > QUIET_FLIGHTS * self.flight_s:
            self.start_toss(t_s)
        if not self.tossing:
            return self.sinusoid.at(t_s)
        return self.up.at(t_s) if t_s < self.switch_s else self.down.at(t_s)


class ArmTrace:
    """The paddle's measured motion at the last ticks; a time between two
    ticks is read back from the quadratic the paddle followed (its commanded
    acceleration), exact for a paddle that follows its commands."""

    def __init__(self):
        self.samples = collections.deque()  # (t_s, position, velocity, acceleration_before)

    def record(self, t_s, position, velocity, acceleration_before):
        self.samples.append((t_s, position, velocity, acceleration_before))
        if len(self.samples) > TRACE_CAPACITY:
            self.samples.popleft()

    def at(self, t_s):
        """(position, velocity) at t_s, or None when older than the trace or in its future."""
        if not self.samples or not math.isfinite(t_s) or t_s > self.samples[-1][0]:
            return None
        i = bisect.bisect_left(self.samples, t_s, key=lambda entry: entry[0])
        t_end, position, velocity, a = self.samples[i]
        if i == 0 and t_end > t_s:
            return None
        back = t_end - t_s
        return (position - velocity * back + 0.5 * a * back * back, velocity - a * back)


def observe_velocity(previous, current, e, g):
    """(4.14): v_hat[k] from two impacts (t, s, s_dot)."""
    dt = current[0] - previous[0]
    return e * g / 2.0 * dt - e * (current[1] - previous[1]) / dt + (1.0 + e) * current[2]


def consistent_flight(previous, current, g, min_flight_s):
    """A flight (3.4) from previous to current: the ball left faster than the
    paddle and came back faster downward than the paddle."""
    dt = current[0] - previous[0]
    if not dt >= min_flight_s or not math.isfinite(dt):
        return False
    v_previous = (current[1] - previous[1]) / dt + g / 2.0 * dt
    v_before = v_previous - g * dt
    return v_previous > previous[2] and v_before < current[2]


class Plan:
    def __init__(self):
        self.path, self.t_u, self.v_after, self.slot, self.window_s = Quadratic(), 0.0, 0.0, 0, 0.0


class Deadbeat(Controller):
    plants = ("ball",)
    parameters = [
        Parameter("position_ref_m", 0.0, -10.0, 10.0, "m", "s_rho: the impact position aimed at (4.4)"),
        Parameter("velocity_ref_mps", 4.905, 1e-3, 100.0, "m/s", "v_rho: the post-impact velocity aimed at (4.6)"),
        Parameter("gamma_mps2", None, -100.0, 100.0, "m/s^2",
                  "the paddle's acceleration at impact (4.7); not given: gamma_dyn (4.21) from the estimated e"),
        Parameter("window", 0.4, 0.05, 0.49, "",
                  "an impact is accepted within this fraction of the predicted flight from the predicted time"),
    ]

    def reset(self, constants, t0):
        super().reset(constants, t0)
        self.g, self.e = constants.g_mps2, constants.restitution
        self.arm_min, self.arm_max = constants.arm_min[0], constants.arm_max[0]
        e, g = self.e, self.g
        self.gamma = -(e * e) / ((1.0 + e) * (1.0 + e)) * g if math.isnan(self.gamma_mps2) else self.gamma_mps2
        self.trace = ArmTrace()
        self.queued = []
        self.last_acceleration = 0.0
        self.impact_number = 0
        self.have_last = self.tracking = False
        self.last = (0.0, 0.0, 0.0)  # last accepted (or assumed) impact: (t, s, s_dot)
        self.plan = Plan()
        self.fallback = Fallback()
        self.have_prior = self.last_measured = False
        self.prior, self.prior_plan = (0.0, 0.0, 0.0), Plan()
        self.assumed_velocity = 0.0
        self.pending = self.previous_is_fallback = False
        self.previous = self.ball = self.cautious = self.safe = Quadratic()
        self.pending_deadline_s = 0.0
        self.rejections_in_row = self.virtual_in_row = 0
        self.enter_fallback(t0)

    def on_impact(self, event):
        if event.arm == 0 and math.isfinite(event.t_s):
            self.queued.append(event.t_s)

    def on_tick(self, arms):
        t = arms.t_s
        self.trace.record(t, arms.position[0], arms.velocity[0], self.last_acceleration)
        self.queued.sort()
        for t_event in self.queued:
            self.handle(t_event, t)
        self.queued = []
        if self.tracking and t > self.plan.t_u + self.plan.window_s:
            self.virtual_impact(t)
        p, v, a = self.command(t)
        command = clamp_to_range(Command([p], [v], [a]), self.constants)
        self.last_acceleration = command.acceleration[0]
        return command

    def reference_flight(self):
        flight = 2.0 * self.velocity_ref_mps / self.g  # (3.8)
        return flight if math.isfinite(flight) and flight > 0 else 1.0

    def handle(self, t_event, t_now):
        arm = self.trace.at(t_event)
        if arm is None:  # older than the trace: cannot be used
            return
        impact = (t_event, arm[0], arm[1])
        self.fallback.last_event_s = t_now
        if self.tracking:
            self.track(impact, t_now)
        else:
            self.acquire(impact, t_now)

    def acquire(self, impact, t_now):
        min_flight = MIN_FLIGHT_FRACTION * self.reference_flight()
        consistent = self.have_last and consistent_flight(self.last, impact, self.g, min_flight)
        self.impact_number += 1
        if not consistent:  # the first of a pair, or a pair no flight links: start again from it
            self.last, self.have_last = impact, True
            return
        self.start_tracking(impact, observe_velocity(self.last, impact, self.e, self.g), t_now)  # (4.14)

    def start_tracking(self, impact, v_hat, t_now):
        plan = self.make_plan(impact, v_hat)
        self.last, self.have_last = impact, True
        if plan is None:  # keep acquiring from this impact
            return
        self.install(plan, impact, v_hat, t_now)
        self.have_prior, self.last_measured, self.tracking = False, True, True
        self.rejections_in_row = self.virtual_in_row = 0

    def reject(self, t_now):
        self.rejections_in_row += 1
        if self.rejections_in_row >= FAULT_COUNT:
            self.have_last = False
            self.enter_fallback(t_now)

    def supersedes(self, impact):
        """A detection nearer the previous prediction than the one accepted
        for it replaces it (a false detection just before the true one)."""
        if not self.have_prior or not self.last_measured or impact[0] <= self.last[0]:
            return False
        offset = abs(impact[0] - self.prior_plan.t_u)
        min_flight = MIN_FLIGHT_FRACTION * (self.prior_plan.t_u - self.prior[0])
        return (offset <= self.prior_plan.window_s and offset < 0.5 * abs(self.last[0] - self.prior_plan.t_u)
                and consistent_flight(self.prior, impact, self.g, min_flight))

    def confirms_assumed(self, impact):
        """After an assumed impact the flight to a measured one must leave with
        about the velocity assumed (3.4)."""
        dt = impact[0] - self.last[0]
        implied = (impact[1] - self.last[1]) / dt + self.g / 2.0 * dt
        return abs(implied - self.assumed_velocity) <= ASSUMED_TOLERANCE * abs(self.assumed_velocity)

    def track(self, impact, t_now):
        superseding = self.supersedes(impact)
        start = self.prior if superseding else self.last
        predicted = self.prior_plan if superseding else self.plan
        min_flight = MIN_FLIGHT_FRACTION * (predicted.t_u - start[0])
        if not superseding and (abs(impact[0] - self.plan.t_u) > self.plan.window_s
                                or not consistent_flight(self.last, impact, self.g, min_flight)
                                or (not self.last_measured and not self.confirms_assumed(impact))):
            self.reject(t_now)
            return
        v_hat = observe_velocity(start, impact, self.e, self.g)  # (4.14)
        if not superseding:
            self.prior, self.prior_plan, self.have_prior = self.last, self.plan, True
        self.last_measured = True
        self.impact_number = predicted.slot
        self.rejections_in_row = self.virtual_in_row = 0
        self.last, self.have_last = impact, True
        plan = self.make_plan(impact, v_hat)
        if plan is None:  # no plan reaches the reference: re-acquire
            self.enter_fallback(t_now)
            return
        self.install(plan, impact, v_hat, t_now)

    def virtual_impact(self, t_now):
        """No impact by the window's end: assume it happened as planned."""
        arm = self.trace.at(self.plan.t_u)
        if arm is None:
            arm = self.plan.path.at(self.plan.t_u)[:2]
        impact = (self.plan.t_u, arm[0], arm[1])
        v_after = self.plan.v_after
        self.impact_number = self.plan.slot
        self.prior, self.prior_plan, self.have_prior = self.last, self.plan, True
        self.last_measured = False
        self.assumed_velocity = v_after
        self.last, self.have_last = impact, True
        self.virtual_in_row += 1
        plan = None if self.virtual_in_row >= FAULT_COUNT else self.make_plan(impact, v_after)
        if plan is None:
            self.have_last = False
            self.enter_fallback(t_now)
            return
        self.install(plan, impact, v_after, t_now)

    def enter_fallback(self, t_now):
        center = clamp(self.position_ref_m, self.arm_min, self.arm_max)
        latest = self.trace.samples[-1][1] if self.trace.samples else center
        self.fallback.start(self.e, self.g, self.reference_flight(), center, t_now, latest)
        self.tracking = self.pending = False

    def make_plan(self, impact, v_hat):
        if not math.isfinite(v_hat):
            return None
        plan = self.plan_deadbeat(impact, v_hat)
        if plan is None:
            return None
        plan.window_s = self.window * (plan.t_u - impact[0])
        position, velocity, _ = plan.path.at(plan.t_u)
        ok = (math.isfinite(position) and math.isfinite(velocity) and math.isfinite(plan.v_after)
              and plan.t_u > impact[0])
        return plan if ok else None

    def plan_deadbeat(self, impact, v_hat):
        g, e = self.g, self.e
        q_min = MIN_APPROACH_FRACTION * abs(self.velocity_ref_mps)
        # (4.4): aim at s_rho; where the ball cannot reach it with an approach
        # speed of at least q_min (or it lies outside the paddle's range), aim lower.
        s_target = min(self.position_ref_m, self.arm_max)
        disc = v_hat * v_hat - 2.0 * g * (s_target - impact[1])
        if disc < q_min * q_min:
            s_target = impact[1] + (v_hat * v_hat - q_min * q_min) / (2.0 * g)
            disc = q_min * q_min
        if s_target < self.arm_min:
            s_target = self.arm_min
            disc = v_hat * v_hat - 2.0 * g * (s_target - impact[1])
        if not disc > 0:
            return None
        q = math.sqrt(disc)  # |v^-[k+1]|
        t_u = impact[0] + (v_hat + q) / g  # (4.5)
        v_rho = self.velocity_ref_mps
        sdot_u = (v_rho - e * q) / (1.0 + e)  # (4.6)
        plan = Plan()
        plan.path = Quadratic(t_u, s_target, sdot_u, self.gamma)  # (4.7)
        plan.t_u, plan.v_after, plan.slot = t_u, v_rho, self.impact_number + 1
        return plan

    def install(self, plan, impact, v_hat, t_now):
        # What the paddle follows until now stays available to the guard.
        if not self.tracking:
            self.previous_is_fallback = True
        elif not self.pending:
            self.previous_is_fallback = False
            self.previous = self.plan.path
        self.plan = plan
        g, separation = self.g, max(0.0, v_hat - impact[2])
        t_k, s_k, sdot_k = impact
        self.ball = Quadratic(t_k, s_k, v_hat, -g)  # beta_hat (3.4)
        self.cautious = Quadratic(t_k, s_k, sdot_k + CAUTIOUS_FRACTION * separation, -g)
        self.safe = Quadratic(t_k, s_k, sdot_k, -g)
        ball, path = self.ball.at(t_now), plan.path.at(t_now)
        self.pending = self.cautious.at(t_now)[0] - path[0] < GUARD_MARGIN_M
        if not self.pending:
            return
        # The gap to beta_hat is a quadratic in time: past its maximum the plan may
        # be taken as soon as it is below beta_hat; never later than half-way.
        a2 = 0.5 * (ball[2] - path[2])
        a1 = ball[1] - path[1]
        half_way = 0.5 * (t_now + plan.t_u)
        self.pending_deadline_s = min(t_now - a1 / (2.0 * a2), half_way) if (a2 < 0 and a1 > 0) else half_way

    def command(self, t_s):
        if not self.tracking:
            return self.fallback.at(t_s)
        path = self.plan.path.at(t_s)
        if not self.pending:
            return path
        # Take the plan once it is below the ball by a margin, the ball estimated
        # with a quarter of its estimated separation speed.
        below_cautious = self.cautious.at(t_s)[0] - path[0]
        below_estimate = self.ball.at(t_s)[0] - path[0]
        if below_cautious >= GUARD_MARGIN_M or (t_s >= self.pending_deadline_s and below_estimate >= GUARD_MARGIN_M):
            self.pending = False
            return path
        # Meanwhile the lower of the previous trajectory and the paddle's own free
        # fall from the impact, which the ball (it left faster) never meets.
        previous = self.fallback.at(t_s) if self.previous_is_fallback else self.previous.at(t_s)
        safe = self.safe.at(t_s)
        return previous if previous[0] < safe[0] else safe
