"""The module's numbers are the program's: `wiper analytic ... --json` and
impacts.csv, compared bit for bit, for several cases of every model."""

import math
import unittest

import numpy

import program
import wiper

# Each model with orbits that exist: period one and two, other angles,
# restitutions, gravities and frequencies, the planar geometry.
CASES = [
    ("rotational", dict(amplitude_deg=10.0)),
    ("rotational", dict(amplitude_deg=12.0, e=0.8, theta_deg=35.0, n=3, m=2)),
    ("rotational", dict(amplitude_deg=20.0, n=2, m=1)),
    ("rotational", dict(amplitude_deg=12.0, theta_deg=45.0, e=0.6, omega=4.0)),
    ("linear", dict(amplitude_m=0.2)),
    ("linear", dict(amplitude_m=0.3, n=2, m=1, g=3.0)),
    ("ball", dict(amplitude_m=0.05, omega=12.0)),
    ("ball", dict(amplitude_m=0.3, omega=12.0, n=2, e=0.5)),
    ("ball-map", dict(amplitude_m=0.05, omega=12.0)),
    ("ball-map", dict(amplitude_m=0.12, omega=10.0, n=2)),
    ("planar", dict(amplitude_deg=10.0)),
    ("planar", dict(amplitude_deg=12.0, pivot_separation_m=0.1, puck_radius_m=0.02)),
]


class FixedPointParity(unittest.TestCase):
    def test_fixed_points_eigenvalues_and_quantities(self):
        for model, keywords in CASES:
            with self.subTest(model=model, **keywords):
                expected = program.fixed_point_json(model, **keywords)
                got = wiper.fixed_point(model, **keywords)
                self.assertEqual(got["command"], expected["command"])
                # Same names, order, values and types (a count stays an int).
                self.assertEqual(list(got["parameters"].items()),
                                 list(expected["parameters"].items()))
                for name, value in expected["parameters"].items():
                    self.assertIs(type(got["parameters"][name]), type(value), name)
                self.assertEqual(list(got["quantities"]), [q["name"] for q in expected["quantities"]])
                for q in expected["quantities"]:
                    mine = got["quantities"][q["name"]]
                    self.assertTrue(program.same_double(q["value"], mine["value"]),
                                    (q["name"], q["value"], mine["value"]))
                    self.assertEqual((mine["unit"], mine["equation"]), (q["unit"], q["equation"]))
                self.assertEqual(len(got["eigenvalues"]), len(expected["eigenvalues"]))
                self.assertEqual(got["eigenvalues"].dtype, numpy.complex128)
                for value, modulus, e in zip(got["eigenvalues"], got["moduli"],
                                             expected["eigenvalues"]):
                    self.assertTrue(program.same_double(e["re"], float(value.real)), (e, value))
                    self.assertTrue(program.same_double(e["im"], float(value.imag)), (e, value))
                    self.assertTrue(program.same_double(e["abs"], float(modulus)), (e, modulus))
                self.assertTrue(program.same_double(expected["spectral_radius"],
                                                    got["spectral_radius"]))
                self.assertEqual(got["verdict"], expected["verdict"])
                # The Jacobian is the one whose eigenvalues those are.
                spectrum = wiper.eigenvalues(got["jacobian"])
                self.assertEqual(spectrum["eigenvalues"].tobytes(), got["eigenvalues"].tobytes())
                self.assertEqual(got["fixed_point"].dtype, numpy.float64)
                self.assertEqual(got["jacobian"].shape, (len(got["fixed_point"]) - (model.startswith("ball")),) * 2)


def parsed_cell(text):
    return math.nan if text == "" else float(text)


class IterationParity(unittest.TestCase):
    def test_iterate_matches_json_and_impacts_csv(self):
        for model, keywords in CASES:
            with self.subTest(model=model, **keywords):
                expected, columns = program.iterate_json(model, 40, 0.02, **keywords)
                got = wiper.iterate(model, returns=40, perturbation=0.02, **keywords)
                self.assertEqual(list(got["parameters"].items()),
                                 list(expected["parameters"].items()))
                self.assertEqual(list(got["quantities"]), [q["name"] for q in expected["quantities"]])
                for q in expected["quantities"]:
                    self.assertTrue(program.same_double(q["value"], got["quantities"][q["name"]]["value"]),
                                    (q["name"], q["value"], got["quantities"][q["name"]]["value"]))
                self.assertEqual(got["outcome"], expected["outcome"])
                self.assertEqual(got["reason"], expected.get("reason", ""))
                self.assertEqual(list(got["impacts"]), list(columns))
                for name, cells in columns.items():
                    mine = got["impacts"][name]
                    self.assertEqual(len(mine), len(cells), name)
                    if mine.dtype == numpy.int64:
                        self.assertEqual([str(v) for v in mine], cells, name)
                    elif mine.dtype == numpy.float64:
                        for text, value in zip(cells, mine):
                            self.assertEqual(parsed_cell(text).hex(), float(value).hex(), (name, text))
                    else:
                        self.assertEqual(list(mine), cells, name)

    def test_ball_map_iterates_through_the_programs_impacts(self):
        # From the program's first impact state, the module's one-step map
        # lands on each of the next impacts exactly.
        for model, keywords in CASES:
            if not model.startswith("ball"):
                continue
            with self.subTest(model=model, **keywords):
                _, columns = program.iterate_json(model, 20, 0.01, **keywords)
                table = numpy.array([[float(v) for v in columns[c]] for c in ("t_s", "s_m", "v_mps")]).T
                run = wiper.iterate_map(model, table[0], 20, **keywords)
                self.assertTrue(run["completed"], run["reason"])
                self.assertEqual(run["states"].tobytes(), table.tobytes())
                self.assertEqual(wiper.return_map(model, table[3], **keywords).tobytes(),
                                 table[4].tobytes())

    def test_wedge_return_map_iterates_through_the_programs_returns(self):
        # The program perturbs the fixed point by the perturbation times the
        # largest of the first three coordinates, then iterates the return
        # map; its impacts.csv holds the state in physical units.
        for model, keywords in CASES:
            if model not in ("rotational", "linear"):
                continue
            with self.subTest(model=model, **keywords):
                report, columns = program.iterate_json(model, 15, 0.01, **keywords)
                fixed = wiper.fixed_point(model, **keywords)
                x0 = fixed["fixed_point"]
                start = x0 + 0.01 * numpy.max(numpy.abs(x0[:3]))
                run = wiper.iterate_map(model, start, 15, **keywords)
                rows = len(columns["return"])
                self.assertEqual(run["completed"], report["outcome"] == "completed")
                x = run["states"][:rows]
                g = fixed["parameters"]["g_mps2"]
                w = fixed["parameters"]["omega_radps"]
                physical = {"Vr_mps": x[:, 0] * g / w, "Vn_mps": x[:, 1] * g / w,
                            "R_m": x[:, 2] * math.pi * g / (w * w),
                            "phase_deg": x[:, 3] * 180.0 / math.pi}
                for name, values in physical.items():
                    self.assertEqual([float(c).hex() for c in columns[name]],
                                     [float(v).hex() for v in values], name)

    def test_planar_return_map_holds_its_fixed_point(self):
        for model, keywords in CASES:
            if model != "planar":
                continue
            with self.subTest(**keywords):
                fixed = wiper.fixed_point(model, **keywords)
                x = fixed["fixed_point"]
                image = wiper.return_map(model, x, **keywords)
                residual = fixed["quantities"]["Newton residual |P(x) - x| / |x|"]["value"]
                scale = numpy.max(numpy.abs(x[:3]))
                self.assertLessEqual(numpy.linalg.norm(image - x) / scale, max(residual, 1e-10) * 10)


if __name__ == "__main__":
    unittest.main()
