"""wiper_control: write a wiper controller in Python.

A controller is a class with three methods, the same as a built-in's
(src/controllers/controller.h):

    reset(constants, t0)   once before a run, with the constants a real
                           controller would know (estimated e, g, theta, the
                           arms' geometry and range, the control period)
    on_impact(event)       each MEASURED impact (time, arm)
    on_tick(arms)          each control tick: the arms' measured position and
                           rate in, a Command out (position, rate and
                           acceleration per arm)

and a declared parameter list, which wiper validates exactly as a built-in's.
The program runs the class in its own python3 process (wiper_control.host),
so a law that raises, returns rubbish or never returns ends its run as a
controller fault, with everything recorded so far kept.

    import math
    from wiper_control import Command, Controller, Parameter

    class Sine(Controller):
        plants = ("wiper",)
        parameters = [Parameter("amplitude_deg", 9.0, 0.0, 45.0, "deg", "amplitude A")]

        def on_tick(self, arms):
            a = math.radians(self.amplitude_deg) * math.sin(arms.t_s)
            return Command(position=(a, -a), velocity=(0.0, 0.0), acceleration=(0.0, 0.0))

This module is pure Python (no numpy, no extension): a law needs nothing else.
"""

from wiper_control.controller import (
    PLANTS,
    Arms,
    Command,
    Constants,
    Controller,
    Impact,
    Parameter,
    clamp_to_range,
)

__all__ = [
    "PLANTS",
    "Arms",
    "Command",
    "Constants",
    "Controller",
    "Impact",
    "Parameter",
    "clamp_to_range",
]
