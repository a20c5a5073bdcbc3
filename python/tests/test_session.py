"""fvp.run_session: a short, small session writes a capture folder with the
views it reports, within its budget; bad input raises fvp.Error naming it."""

import os
import shutil
import tempfile
import unittest

import fvp
from fvp import sim


class RunSession(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, self.work)
        self.scene = os.path.join(self.work, "scene.yaml")
        sim.Scene.generate("spindle", "low", seed=1).write(self.scene)

    def test_a_short_session_writes_its_views(self):
        out = os.path.join(self.work, "trial")
        budget = 30.0  # the first capture alone charges the 10.5 s latency
        # Fixed compute costs: the budget does not depend on this machine's load.
        summary = fvp.run_session(self.scene, planner="fvp", budget=budget, out=out, scale=0.25,
                                  compute_time="fixed", workspace_samples=20000)
        self.assertEqual(summary["planner"], "fvp")
        self.assertEqual(str(summary["output"]), out)
        self.assertGreaterEqual(summary["views"], 1)
        # Over by at most the last step's planning compute (fixed: well under 2 s).
        self.assertLessEqual(summary["budget_used_s"], budget + 2)
        capture = fvp.CaptureFolder(out)
        self.assertEqual(len(capture.frame_ids), summary["views"])
        self.assertEqual(capture.camera.width, 360)  # 1440 x 0.25
        capture.validate()
        for name in ("run.csv", "session.yaml", "ground_truth.yaml", "attention.yaml"):
            self.assertTrue(os.path.isfile(os.path.join(out, name)), name)

    def test_bad_input_raises_fvp_error(self):
        missing = os.path.join(self.work, "no-scene.yaml")
        with self.assertRaises(fvp.Error) as caught:
            fvp.run_session(missing, out=os.path.join(self.work, "a"))
        self.assertEqual(caught.exception.path, missing)
        with self.assertRaises(fvp.Error) as caught:
            fvp.run_session(self.scene, planner="no-such-planner", out=os.path.join(self.work, "b"))
        self.assertIn("no-such-planner", str(caught.exception))
        with self.assertRaises(ValueError):
            fvp.run_session(self.scene, budget=-1, out=os.path.join(self.work, "c"))


if __name__ == "__main__":
    unittest.main()
