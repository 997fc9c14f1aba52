"""docs/python.md's tour runs as printed."""

import contextlib
import io
import os
import re
import unittest

DOC = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "python.md")


class Tour(unittest.TestCase):
    def test_the_python_blocks_of_docs_python_md_run(self):
        with open(DOC) as doc:
            blocks = re.findall(r"```python\n(.*?)```", doc.read(), re.S)
        self.assertTrue(blocks)
        for block in blocks:
            with contextlib.redirect_stdout(io.StringIO()) as printed:
                exec(compile(block, DOC, "exec"), {})
            # The tour's first line prints the verdict of the period-one orbit at 10 deg.
            self.assertTrue(printed.getvalue().startswith("stable 0.9239904195535452\n"))


if __name__ == "__main__":
    unittest.main()
