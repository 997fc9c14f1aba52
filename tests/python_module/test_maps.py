"""The one-impact maps B (6.3) and B~ (6.60) on the orbits' own states: one
impact from the right state lands on the left one, the next back on the right
one a pattern later, to rounding."""

import math
import unittest

import numpy

import wiper

WEDGE_CASES = [
    ("rotational", dict(amplitude_deg=10.0)),
    ("rotational", dict(amplitude_deg=20.0, n=2, m=1)),
    ("rotational", dict(amplitude_deg=12.0, e=0.8, theta_deg=35.0, n=3, m=2)),
    ("linear", dict(amplitude_m=0.3, n=2, m=1, g=3.0)),
]


class MapStep(unittest.TestCase):
    def test_one_impact_goes_from_the_orbits_right_state_to_its_left_one(self):
        for model, keywords in WEDGE_CASES:
            with self.subTest(model=model, **keywords):
                states = wiper.orbit_states(model, **keywords)
                scale = numpy.max(numpy.abs(states["right"]))
                first = wiper.map_step(model, states["right"], "right", **keywords)
                self.assertEqual(first["edge"], "left")
                self.assertLess(numpy.max(numpy.abs(first["state"] - states["left"])), 1e-13 * scale * 100)
                second = wiper.map_step(model, first["state"], "left", **keywords)
                self.assertEqual(second["edge"], "right")
                period = 2 * math.pi * keywords.get("n", 1) / wiper.fixed_point(model, **keywords)["parameters"]["omega_radps"]
                expected = states["right"] + numpy.array([period, 0.0, 0.0, 0.0])
                self.assertLess(numpy.max(numpy.abs(second["state"] - expected)), 1e-13 * scale * 100)

    def test_refusals(self):
        with self.assertRaisesRegex(ValueError, "^invalid model = ball: allowed rotational or linear"):
            wiper.map_step("ball", [0.0, 0.0, 1.0, 1.0], amplitude_m=0.05)
        with self.assertRaisesRegex(ValueError, "^invalid edge = top: allowed right or left"):
            wiper.map_step("rotational", [0.0, 0.0, 1.0, 1.0], "top", amplitude_deg=10.0)
        with self.assertRaisesRegex(ValueError, r"^invalid state = 3 values: allowed 4 values, \(t_s, Vr, Vn, R\)"):
            wiper.map_step("rotational", [0.0, 1.0, 1.0], amplitude_deg=10.0)
        with self.assertRaisesRegex(wiper.LostError, "stuck"):
            # Leaving the edge with no normal speed: the puck cannot fly.
            wiper.map_step("rotational", [0.3, 0.0, -1.0, 1.0], amplitude_deg=10.0)

    def test_documented(self):
        for name, cited in (("map_step", ["(6.3)", "(6.60)", "(6.59)", "(6.62)", "Vr = v_r / cos(theta)"]),
                            ("orbit_states", ["(6.46)-(6.51)", "(6.58)"])):
            for text in cited + ["theta_deg", "amplitude_deg"]:
                self.assertIn(text, getattr(wiper, name).__doc__)


if __name__ == "__main__":
    unittest.main()
