"""fvp.sim against the known scene geometry: every pixel labelled as a fruitlet
lies on that fruitlet's ellipsoid (ray-ellipsoid intersection worked out here),
disparity = fx * baseline / depth, and rendering is deterministic."""

import unittest

import numpy as np

import fvp
from fvp import sim

CAMERA = fvp.StereoCamera.field_default().scaled(0.25)  # 360 x 270


class Scenes(unittest.TestCase):
    def test_generation_is_deterministic_and_validated(self):
        a = sim.Scene.generate(topology="bi-axis", foliage="low", seed=7)
        b = sim.Scene.generate(topology="bi-axis", foliage="low", seed=7)
        self.assertEqual((a.topology, a.foliage, a.seed), ("bi-axis", "low", 7))
        self.assertGreater(len(a.fruitlets), 0)
        for fa, fb in zip(a.fruitlets, b.fruitlets):
            np.testing.assert_array_equal(fa["center"], fb["center"])
        self.assertTrue(set(a.target_fruitlets) <= {f["id"] for f in a.fruitlets})
        with self.assertRaises(fvp.Error):
            sim.Scene.generate(topology="palmette")


class Render(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scene = sim.Scene.generate("spindle", "low", seed=2)
        cls.pose = cls.scene.frontal_view(0.3)
        cls.frame = sim.render(cls.scene, cls.pose, camera=CAMERA, wind=False, noise=False)

    def test_arrays_have_the_right_shape_and_dtype(self):
        f = self.frame
        h, w = CAMERA.height, CAMERA.width
        self.assertEqual((f["left"].shape, f["left"].dtype), ((h, w, 3), np.uint8))
        self.assertEqual((f["right"].shape, f["right"].dtype), ((h, w, 3), np.uint8))
        for key in ("depth", "disparity"):
            self.assertEqual((f[key].shape, f[key].dtype), ((h, w), np.float32))
        self.assertEqual((f["instances"].shape, f["instances"].dtype), ((h, w), np.uint16))
        np.testing.assert_array_equal(f["wind"], np.zeros((len(self.scene_clusters()), 3)))

    def scene_clusters(self):
        return {fr["cluster"] for fr in self.scene.fruitlets}

    def test_disparity_is_fx_baseline_over_depth(self):
        depth, disparity = self.frame["depth"], self.frame["disparity"]
        hit = depth > 0
        self.assertGreater(hit.mean(), 0.1)
        np.testing.assert_allclose(disparity[hit], CAMERA.fx * CAMERA.baseline / depth[hit],
                                   rtol=1e-5)
        self.assertTrue((disparity[~hit] == 0).all())

    def test_fruitlet_pixels_lie_on_their_ellipsoids(self):
        instances, depth = self.frame["instances"], self.frame["depth"]
        world_to_camera = np.linalg.inv(self.pose)
        target = set(self.scene.target_fruitlets)
        seen = set()
        for fruitlet in self.scene.fruitlets:
            rows, cols = np.nonzero(instances == fruitlet["id"] + 1)
            if len(rows) == 0:
                continue
            seen.add(fruitlet["id"])
            # Rays through the pixel centres, left optical frame, z = 1.
            rays = np.stack([(cols - CAMERA.cx) / CAMERA.fx, (rows - CAMERA.cy) / CAMERA.fy,
                             np.ones(len(rows))], axis=1)
            centre = world_to_camera[:3, :3] @ fruitlet["center"] + world_to_camera[:3, 3]
            axes = world_to_camera[:3, :3] @ fruitlet["axes"]
            # |diag(1/r) axes^T (t ray - centre)| = 1: a quadratic in t (t = depth).
            a_ray = (axes.T @ rays.T).T / fruitlet["radii"]
            a_c = (axes.T @ centre) / fruitlet["radii"]
            qa, qb, qc = (a_ray ** 2).sum(1), -2 * a_ray @ a_c, a_c @ a_c - 1
            discriminant = qb ** 2 - 4 * qa * qc
            self.assertTrue((discriminant >= 0).all(), "a labelled pixel's ray misses fruitlet %d"
                            % fruitlet["id"])
            nearest = (-qb - np.sqrt(discriminant)) / (2 * qa)
            np.testing.assert_allclose(depth[rows, cols], nearest, atol=2e-5)
        self.assertTrue(target & seen, "the frontal view sees no target fruitlet")

    def test_same_seed_same_frame_and_noise_changes_pixels(self):
        renderer = sim.Renderer(self.scene)
        a = renderer.render(self.pose, camera=CAMERA, seed=5)
        b = renderer.render(self.pose, camera=CAMERA, seed=5)
        c = renderer.render(self.pose, camera=CAMERA, seed=6)
        np.testing.assert_array_equal(a["left"], b["left"])
        np.testing.assert_array_equal(a["wind"], b["wind"])
        self.assertFalse(np.array_equal(a["left"], c["left"]))
        # Wind moves clusters by millimetres, not more than ~1 cm.
        moved = np.linalg.norm(a["wind"], axis=1)
        self.assertTrue((moved > 0).any() and (moved < 0.015).all(), moved)

    def test_a_bad_pose_is_a_value_error(self):
        with self.assertRaises(ValueError):
            sim.render(self.scene, np.ones((4, 4)), camera=CAMERA)


if __name__ == "__main__":
    unittest.main()
