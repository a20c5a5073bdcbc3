"""examples/python/size_and_plot.py runs on the disc capture: all three discs
matched, and the plot written as a PNG."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import disc_capture

SOURCE = os.environ.get("FVP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "../.."))


class SizeAndPlot(unittest.TestCase):
    def test_sizes_and_plots_a_capture(self):
        work = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, work)
        disc_capture.write(os.path.join(work, "discs"))
        plot = os.path.join(work, "sizes.png")
        run = subprocess.run([sys.executable, os.path.join(SOURCE, "examples/python/size_and_plot.py"),
                              os.path.join(work, "discs"), "-o", plot],
                             capture_output=True, text=True, check=True)
        self.assertIn("3 sized, MP 100.0%", run.stdout)
        with open(plot, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    unittest.main()
