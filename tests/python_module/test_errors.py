"""Bad arguments raise ValueError with the program's own message; every
function documents its equations, keywords and units."""

import unittest

import numpy

import program
import wiper

# (module call, the same request to the program)
BAD = [
    (dict(model="rotational", amplitude_deg=1.0), ["fixed-point", "--model", "rotational", "--amplitude-deg", "1"]),
    (dict(model="rotational"), ["fixed-point", "--model", "rotational"]),
    (dict(model="rotational", amplitude_m=0.1), ["fixed-point", "--model", "rotational", "--amplitude-m", "0.1"]),
    (dict(model="linear", amplitude_deg=5.0), ["fixed-point", "--model", "linear", "--amplitude-deg", "5"]),
    (dict(model="ball", amplitude_m=-1.0), ["fixed-point", "--model", "ball", "--amplitude-m", "-1"]),
    (dict(model="ball", amplitude_m=0.01, omega=12.0), ["fixed-point", "--model", "ball", "--amplitude-m", "0.01", "--omega", "12"]),
    (dict(model="rotational", amplitude_deg=10.0, e=1.5), ["fixed-point", "--model", "rotational", "--amplitude-deg", "10", "--e", "1.5"]),
    (dict(model="rotational", amplitude_deg=10.0, theta_deg=95.0), ["fixed-point", "--model", "rotational", "--amplitude-deg", "10", "--theta-deg", "95"]),
    (dict(model="rotational", amplitude_deg=10.0, n=1, m=2), ["fixed-point", "--model", "rotational", "--amplitude-deg", "10", "--n", "1", "--m", "2"]),
    (dict(model="rotational", amplitude_deg=20.0, n=3, m=2, rho=1.05), ["fixed-point", "--model", "rotational", "--amplitude-deg", "20", "--n", "3", "--m", "2", "--rho", "1.05"]),
    (dict(model="planar", amplitude_deg=10.0, arm_length_m=-1.0), ["fixed-point", "--model", "planar", "--amplitude-deg", "10", "--arm-length-m", "-1"]),
    (dict(model="planar", amplitude_deg=10.0, g=0.0), ["fixed-point", "--model", "planar", "--amplitude-deg", "10", "--g", "0"]),
]


class Errors(unittest.TestCase):
    def test_value_errors_carry_the_programs_message(self):
        for keywords, arguments in BAD:
            with self.subTest(**keywords):
                expected = program.error_message(arguments)
                with self.assertRaises(ValueError) as raised:
                    wiper.fixed_point(**keywords)
                self.assertEqual(str(raised.exception), expected)

    def test_iterate_refuses_what_the_program_refuses(self):
        for returns, perturbation in ((0, 0.01), (10, 0.7)):
            with self.subTest(returns=returns, perturbation=perturbation):
                expected = program.error_message(
                    ["iterate", "--model", "rotational", "--amplitude-deg", "10", "--returns",
                     str(returns), "--perturbation", repr(perturbation), "--out", "/nonexistent/x"])
                with self.assertRaises(ValueError) as raised:
                    wiper.iterate("rotational", returns=returns, perturbation=perturbation,
                                  amplitude_deg=10.0)
                self.assertEqual(str(raised.exception), expected)

    def test_unknown_model_and_keyword(self):
        with self.assertRaisesRegex(ValueError, "^invalid model = wedge: allowed rotational, linear"):
            wiper.fixed_point("wedge", amplitude_deg=10.0)
        with self.assertRaisesRegex(TypeError, "unexpected keyword argument 'amplitude'"):
            wiper.fixed_point("rotational", amplitude=10.0)
        with self.assertRaisesRegex(TypeError, "theta_deg must be a number"):
            wiper.fixed_point("rotational", amplitude_deg=10.0, theta_deg="40")
        with self.assertRaisesRegex(TypeError, "n must be an integer"):
            wiper.fixed_point("rotational", amplitude_deg=10.0, n=1.5)

    def test_section_points_and_matrices_are_checked(self):
        with self.assertRaisesRegex(ValueError, "^invalid x = 3 values: allowed 4 values"):
            wiper.return_map("rotational", [1.0, 2.0, 3.0], amplitude_deg=10.0)
        with self.assertRaisesRegex(ValueError, "^invalid jacobian = an array of shape \\(2, 3\\)"):
            wiper.eigenvalues(numpy.zeros((2, 3)))
        with self.assertRaises(wiper.LostError):
            # A ball that starts below the paddle cannot fly.
            wiper.return_map("ball", [0.1, -1.0, -2.0], amplitude_m=0.05, omega=12.0)
        self.assertTrue(issubclass(wiper.LostError, RuntimeError))


class Docstrings(unittest.TestCase):
    def test_every_function_cites_its_equations_and_keywords(self):
        self.assertIn("(6.60)", wiper.__doc__)
        equations = {
            "fixed_point": ["(6.63)", "(6.60)", "(6.3)", "(4.1)", "(3.17)", "(6.48)"],
            "iterate": ["impacts.csv", "spectral radius"],
            "return_map": ["(3.4)", "(3.5)", "(6.60)", "(6.3)", "(5.1)-(5.2)", "(6.62)"],
            "iterate_map": ["return_map()"],
            "eigenvalues": ["unit circle"],
        }
        for name, cited in equations.items():
            doc = getattr(wiper, name).__doc__
            with self.subTest(function=name):
                self.assertTrue(doc)
                for text in cited:
                    self.assertIn(text, doc)
                if name != "eigenvalues":
                    for keyword in ("theta_deg", "A [deg]", "amplitude_m", "omega",
                                    "[m/s^2]", "(5.1)-(5.2)", "pivot_separation_m"):
                        self.assertIn(keyword, doc)

    def test_documented_defaults_are_the_programs(self):
        doc = wiper.fixed_point.__doc__
        defaults = program.fixed_point_json("rotational", amplitude_deg=10.0)["parameters"]
        self.assertIn("theta_deg=%r " % defaults["theta_deg"], doc)
        self.assertIn("e=%r " % defaults["e"], doc)
        self.assertIn("omega=%r " % defaults["omega_radps"], doc)


if __name__ == "__main__":
    unittest.main()
