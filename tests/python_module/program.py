"""The wiper program beside the module: its --json output and its error messages."""

import csv
import json
import math
import os
import subprocess
import tempfile

PROGRAM = os.environ["WIPER_EXECUTABLE"]


def cli_arguments(model, keywords):
    """`wiper analytic` options for the module's keywords (theta_deg -> --theta-deg)."""
    arguments = ["--model", model]
    for name, value in keywords.items():
        arguments += ["--" + name.replace("_", "-"), repr(value)]
    return arguments


def run(arguments):
    return subprocess.run([PROGRAM, "analytic", *arguments], capture_output=True, text=True)


def fixed_point_json(model, **keywords):
    result = run(["fixed-point", *cli_arguments(model, keywords), "--json"])
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def iterate_json(model, returns, perturbation, **keywords):
    """The iterate report and impacts.csv as {column: [cells]} (text cells)."""
    with tempfile.TemporaryDirectory() as out:
        result = run(["iterate", *cli_arguments(model, keywords), "--returns", str(returns),
                      "--perturbation", repr(perturbation), "--no-plot", "--json", "--out", out])
        assert result.returncode in (0, 3), result.stderr  # 3: the puck was lost
        with open(os.path.join(out, "impacts.csv"), newline="") as table:
            rows = list(csv.reader(table))
    columns = {name: [row[i] for row in rows[1:]] for i, name in enumerate(rows[0])}
    return json.loads(result.stdout), columns


def error_message(arguments):
    """The message of a ParameterError, as the program prints it."""
    result = run(arguments)
    assert result.returncode == 2, (result.returncode, result.stdout)
    prefix = "wiper: error: "
    assert result.stderr.startswith(prefix), result.stderr
    return result.stderr[len(prefix):].rstrip("\n")


def same_double(a, b):
    """Bit for bit (float.hex), NaN equal to NaN (JSON's null)."""
    if a is None:
        return isinstance(b, float) and math.isnan(b)
    return isinstance(b, float) and float(a).hex() == b.hex()
