"""A rendered capture, sized by fvp.size_folder and by the fvp-size tool: the
same sizes, size for size. The capture is written through the bindings: fvp.sim
frames (with wind) whose exact instance masks and disparities stand in for a
detector and a stereo matcher."""

import csv
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import fvp
from fvp import sim

TOOLS = os.environ.get("FVP_TOOLS", "")
CAMERA = fvp.StereoCamera.field_default().scaled(0.5)


def write_rendered_capture(folder, scene):
    capture = fvp.CaptureFolder.create(folder, CAMERA)
    renderer = sim.Renderer(scene)
    front = scene.frontal_view(0.3)
    # Five views: the frontal one and four moved 2 cm along the image axes.
    for frame, (dx, dy) in enumerate([(0, 0), (0.02, 0), (-0.02, 0), (0, 0.02), (0, -0.02)]):
        pose = front.copy()
        pose[:3, 3] += front[:3, :3] @ [dx, dy, 0]
        rendered = renderer.render(pose, camera=CAMERA, seed=frame)
        capture.write_pose(frame, pose)
        capture.write_left_image(frame, rendered["left"])
        capture.write_mask(frame, rendered["instances"])
        capture.write_disparity(frame, rendered["disparity"])
    scene.write_ground_truth(os.path.join(folder, "ground_truth.yaml"))
    return capture


@unittest.skipUnless(TOOLS, "FVP_TOOLS (the build's tools folder) not set")
class RenderedCapture(unittest.TestCase):
    def test_size_folder_equals_fvp_size(self):
        work = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, work)
        folder = os.path.join(work, "capture")
        capture = write_rendered_capture(folder, sim.Scene.generate("spindle", "low", seed=4))
        capture.validate()
        out = os.path.join(work, "tool")
        subprocess.run([os.path.join(TOOLS, "fvp-size"), "--out", out, folder], check=True,
                       stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "sizes.csv")) as f:
            expected = [{k: (float(v) if k in ("size_mm", "x", "y", "z", "se_mm") else int(v)) for k, v in r.items()}
                        for r in csv.DictReader(f)]
        sizes = fvp.size_folder(folder)
        self.assertGreater(len(sizes), 0)
        self.assertEqual(sizes, expected)
        # And the sizes are real: the target cluster's fruitlets found and sized.
        metrics = fvp.evaluate(sizes, os.path.join(folder, "ground_truth.yaml"))
        self.assertGreater(metrics["matched"], 0)
        self.assertLess(metrics["mape"], 10)


if __name__ == "__main__":
    unittest.main()
