# The Python twin of tests/plugins/example_plugin.cc, for
# bench/controller_bench.cc: s(t) = A sin(omega t) on every arm, the same
# small work per on_tick, so that the benchmark measures the host's cost.
import math

from wiper_control import Command, Controller, Parameter


class ExampleSinusoid(Controller):
    parameters = [
        Parameter("amplitude", 0.01, 0.0, 1.0, "", "A"),
        Parameter("omega_radps", 30.0, 0.0, 1000.0, "rad/s", "omega"),
    ]

    def on_tick(self, arms):
        A, w = self.amplitude, self.omega_radps
        phase = w * arms.t_s
        s, c = math.sin(phase), math.cos(phase)
        n = self.constants.arm_count
        return Command([A * s] * n, [A * w * c] * n, [-A * w * w * s] * n)
