# A law that holds both arms at rest and goes wrong on demand, as the program
# sees it (tests/cli/run_python_test.cc):
#   fault 0  never
#   fault 1  raises in on_impact at the `at`-th measured impact
#   fault 2  blocks in on_tick from the `at`-th tick on (a loop that never ends)
#   fault 3  returns a string from on_tick from the `at`-th tick on
#   fault 4  raises in reset
#   fault 5  ends its own process (os._exit(3)) in on_tick from the `at`-th tick on
#   fault 6  blocks in on_tick inside C code that never returns to the interpreter
#   fault 7  raises in __init__
import os

from wiper_control import Command, Controller, Parameter


class FaultyLaw(Controller):
    plants = ("wiper", "ball")
    parameters = [
        Parameter("fault", 0.0, 0.0, 7.0, "", "which fault (see the file's header)"),
        Parameter("at", 1000.0, 1.0, 1e9, "", "the impact or tick it happens at"),
    ]

    def __init__(self):
        if self.fault == 7:
            raise KeyError("no such law")

    def reset(self, constants, t0):
        self.ticks = self.impacts = 0
        if self.fault == 4:
            raise RuntimeError("reset refuses to start")

    def on_impact(self, event):
        self.impacts += 1
        if self.fault == 1 and self.impacts >= self.at:
            raise ValueError(f"impact {self.impacts} at t = {event.t_s:.3f} s is one too many")

    def on_tick(self, arms):
        self.ticks += 1
        if self.fault == 2 and self.ticks >= self.at:
            while True:
                pass
        if self.fault == 3 and self.ticks >= self.at:
            return "at rest"
        if self.fault == 5 and self.ticks >= self.at:
            os._exit(3)
        if self.fault == 6 and self.ticks >= self.at:
            sum(range(10**15))  # a C loop that never looks at signals (unlike time.sleep or re)
        return Command((0.0, 0.0), (0.0, 0.0), (0.0, 0.0))
