"""The ```python examples of docs/python.md run as written (as DocExamples checks the YAML)."""

import os
import re
import unittest

from support import SOURCE_DIR

DOC = os.path.join(SOURCE_DIR, "docs", "python.md")


class DocExamples(unittest.TestCase):
    def test_python_blocks_run(self):
        with open(DOC) as f:
            blocks = re.findall(r"^```python\n(.*?)^```", f.read(), re.S | re.M)
        self.assertGreaterEqual(len(blocks), 2)
        namespace = {}
        for i, block in enumerate(blocks):
            with self.subTest(block=i):
                exec(compile(block, f"{DOC} python block {i}", "exec"), namespace)


if __name__ == "__main__":
    unittest.main()
