# A law that uses every call: it counts impacts and commands each arm at
# gain * (the number of impacts seen so far).
from wiper_control import Command, Controller, Parameter


class CountingLaw(Controller):
    name = "counting"
    plants = ("wiper", "square-wedge")
    parameters = [
        Parameter("gain", 0.5, 0.0, 2.0, "rad", "position per impact seen"),
        Parameter("offset", None, -1.0, 1.0, "rad", "optional offset (NaN: none)"),
    ]

    def __init__(self):
        self.impacts = 0

    def reset(self, constants, t0):
        super().reset(constants, t0)
        self.impacts = 0

    def on_impact(self, event):
        self.impacts += 1

    def on_tick(self, arms):
        p = self.gain * self.impacts
        return Command(position=(p, -p), velocity=(arms.t_s, self.t0), acceleration=(self.constants.g_mps2, 0))
