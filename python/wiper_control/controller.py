"""The controller interface seen from Python: the values crossing it and the
base class a law derives from (or imitates: any class with on_tick will do).

Arm coordinates are intrinsic, as in src/core/control_types.h: an arm's
position is its displacement from its nominal pose, positive into the
workspace (rad for Wiper's arms, m for the square wedge's edges and the
ball's paddle); arm 0 is the right arm or the paddle.
"""

import math
from dataclasses import dataclass
from typing import Sequence, Tuple

# Plant names in the order of PlantKind (src/core/control_types.h): the
# wire protocol sends their index.
PLANTS = ("ball", "square-wedge", "wiper")


@dataclass(frozen=True)
class Parameter:
    """One declared parameter: its value arrives as a float, validated by
    wiper against [min, max] with the same messages as a built-in's.
    default None: no default; the value is then NaN unless the user gives
    one (ParameterSpec's NaN: "not given")."""

    name: str
    default: float = None
    min: float = -math.inf
    max: float = math.inf
    unit: str = ""
    meaning: str = ""


@dataclass(frozen=True)
class Constants:
    """What the controller is told at reset (PlantConstants): nominal
    geometry and ESTIMATED model constants."""

    plant: str  # one of PLANTS
    arm_count: int
    g_mps2: float  # gravity in the plane of motion
    restitution: float  # estimated e
    theta_rad: float  # nominal edge angle with the vertical (wedges)
    pivot_separation_m: float
    arm_length_m: float
    arm_min: Tuple[float, float]  # the range each arm may be commanded to
    arm_max: Tuple[float, float]
    tick_s: float  # control period


@dataclass(frozen=True)
class Impact:
    """One measured impact: when the sensor says it happened, on which arm."""

    t_s: float
    arm: int


@dataclass(frozen=True)
class Arms:
    """The arms' own sensors at a control tick."""

    t_s: float
    arm_count: int
    position: Tuple[float, float]
    velocity: Tuple[float, float]


@dataclass
class Command:
    """A setpoint per arm: where it should be now, with its rate and
    acceleration as feed-forward (an ideal arm follows the quadratic until
    the next tick). One number per arm in each sequence."""

    position: Sequence[float]
    velocity: Sequence[float]
    acceleration: Sequence[float]


def clamp_to_range(command, constants):
    """The built-ins' clamp (controllers/controller.cc), number for number:
    each arm's position held in [arm_min, arm_max], the rate and acceleration
    that would push beyond a bound zeroed; a non-finite setpoint becomes the
    range's midpoint at rest."""
    position, velocity, acceleration = [], [], []
    for i in range(constants.arm_count):
        lo, hi = constants.arm_min[i], constants.arm_max[i]
        p, v, a = command.position[i], command.velocity[i], command.acceleration[i]
        if not (math.isfinite(p) and math.isfinite(v) and math.isfinite(a)):
            p, v, a = 0.5 * (lo + hi), 0.0, 0.0
        elif p <= lo:
            p, v, a = lo, max(v, 0.0), max(a, 0.0)
        elif p >= hi:
            p, v, a = hi, min(v, 0.0), min(a, 0.0)
        position.append(p)
        velocity.append(v)
        acceleration.append(a)
    return Command(position, velocity, acceleration)


class Controller:
    """The base of a Python controller. Override on_tick (required), and
    reset and on_impact as the law needs.

    Class attributes:
      name        the controller's name in messages (default: the class's)
      plants      the plant names it applies to (PLANTS); empty: any
      parameters  a list of Parameter; each value becomes an attribute of the
                  instance (self.<name>, a float) before __init__ runs, and
                  self.parameters maps every name to its value
    """

    name = None
    plants = ()
    parameters = ()

    def reset(self, constants, t0):
        """Once before a run (and before any other call). The default keeps
        the constants as self.constants and the start time as self.t0."""
        self.constants = constants
        self.t0 = t0

    def on_impact(self, event):
        """Each measured impact; the default ignores it."""
