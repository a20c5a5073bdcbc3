"""The sizing functions against known answers: a hand-made capture of flat discs
(disc_capture.py), the C++ tests' registration and association cases, a disc
mask of known radius, and metrics worked out by hand."""

import csv
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import disc_capture
import fvp

TOOLS = os.environ.get("FVP_TOOLS", "")


def read_sizes_csv(path):
    with open(path) as f:
        return [{k: (float(v) if k in ("size_mm", "x", "y", "z", "se_mm") else int(v)) for k, v in row.items()}
                for row in csv.DictReader(f)]


class SizeFolder(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp()
        cls.folder = os.path.join(cls.work, "discs")
        disc_capture.write(cls.folder)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work)

    def listing(self):
        return sorted(os.path.relpath(os.path.join(d, f), self.folder)
                      for d, _, files in os.walk(self.folder) for f in files)

    def test_sizes_are_the_disc_diameters_and_nothing_is_written(self):
        before = self.listing()
        sizes = fvp.size_folder(self.folder, surface_centroids=True)
        self.assertEqual(self.listing(), before)
        self.assertEqual(len(sizes), len(disc_capture.FRUITLETS))
        for row in sizes:
            self.assertEqual(set(row), {"fruitlet", "size_mm", "views", "frame", "detection",
                                        "x", "y", "z", "partial", "se_mm"})
            self.assertEqual(row["partial"], 0)  # every disc is seen whole
            self.assertGreaterEqual(row["se_mm"], 0)
            # The sized position names its disc (offsets undone, mean frame within ~3 mm).
            nearest = min(disc_capture.FRUITLETS,
                          key=lambda f: math.dist(f[:3], (row["x"], row["y"], row["z"])))
            self.assertLess(math.dist(nearest[:3], (row["x"], row["y"], row["z"])), 0.005)
            self.assertAlmostEqual(row["size_mm"], nearest[3], delta=0.015 * nearest[3])

    @unittest.skipUnless(TOOLS, "FVP_TOOLS (the build's tools folder) not set")
    def test_equals_fvp_size_size_for_size(self):
        for flags, options in (([], {}),
                               (["--disparity", "max", "--final", "median", "--fixed-frame",
                                 "--min-views", "2", "--tau", "0.006", "--surface-centroids"],
                                dict(disparity="max", final="median", fixed_frame=True,
                                     min_views=2, tau=0.006, surface_centroids=True))):
            out = tempfile.mkdtemp(dir=self.work)
            subprocess.run([os.path.join(TOOLS, "fvp-size"), "--out", out, self.folder] + flags,
                           check=True, stdout=subprocess.DEVNULL)
            expected = read_sizes_csv(os.path.join(out, "sizes.csv"))
            self.assertEqual(fvp.size_folder(self.folder, **options), expected, flags)

    def test_write_true_writes_the_tables_to_out(self):
        out = os.path.join(self.work, "written")
        sizes = fvp.size_folder(self.folder, write=True, out=out)
        for table in ("centroids", "registration", "associations", "ellipses", "sizes"):
            self.assertTrue(os.path.isfile(os.path.join(out, table + ".csv")), table)
        self.assertEqual(read_sizes_csv(os.path.join(out, "sizes.csv")), sizes)
        self.assertFalse(os.path.exists(os.path.join(self.folder, "sizes.csv")))

    def test_bad_options(self):
        with self.assertRaises(TypeError):
            fvp.size_folder(self.folder, no_such_option=1)
        with self.assertRaises(ValueError):
            fvp.size_folder(self.folder, disparity="mean")
        with self.assertRaises(ValueError):
            fvp.size_folder(self.folder, out=self.work)  # out= without write=True

    def test_a_folder_without_camera_info_raises_fvp_error_naming_the_file(self):
        empty = tempfile.mkdtemp(dir=self.work)
        with self.assertRaises(fvp.Error) as caught:
            fvp.size_folder(empty)
        self.assertIn(empty, str(caught.exception))
        self.assertEqual(os.listdir(empty), [])

    def test_evaluate_the_sizes_against_the_ground_truth(self):
        sizes = fvp.size_folder(self.folder, surface_centroids=True)
        metrics = fvp.evaluate(sizes, os.path.join(self.folder, "ground_truth.yaml"))
        self.assertEqual((metrics["gt"], metrics["matched"], metrics["spurious"]), (3, 3, 0))
        self.assertEqual(metrics["mp"], 100.0)
        self.assertLess(metrics["mape"], 1.5)


class Evaluate(unittest.TestCase):
    def test_metrics_worked_out_by_hand(self):
        work = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, work)
        truth = os.path.join(work, "ground_truth.yaml")
        with open(truth, "w") as f:
            f.write("fruitlets:\n"
                    "  - {id: 0, center: {x: 0, y: 0, z: 1}, diameter_mm: 10, color: red}\n"
                    "  - {id: 1, center: {x: 0.05, y: 0, z: 1}, diameter_mm: 8, color: red}\n"
                    "  - {id: 2, center: {x: 0.1, y: 0, z: 1}, diameter_mm: 12, color: red}\n")
        sizes = [dict(fruitlet=0, size_mm=11.0, x=0.001, y=0.0, z=1.0),   # truth 0, +1 mm
                 dict(fruitlet=1, size_mm=7.0, x=0.05, y=0.002, z=1.0),   # truth 1, -1 mm
                 dict(fruitlet=2, size_mm=9.0, x=0.3, y=0.0, z=1.0)]      # nothing within 1 cm
        metrics = fvp.evaluate(sizes, truth)
        self.assertAlmostEqual(metrics["mp"], 200 / 3)
        self.assertAlmostEqual(metrics["mae_mm"], 1.0)
        self.assertAlmostEqual(metrics["mape"], (10.0 + 12.5) / 2)
        self.assertEqual((metrics["gt"], metrics["matched"], metrics["spurious"]), (3, 2, 1))
        pairs = sorted((m["fruitlet"], m["truth_id"]) for m in metrics["matches"])
        self.assertEqual(pairs, [(0, 0), (1, 1)])
        self.assertAlmostEqual(metrics["matches"][0]["distance"] + metrics["matches"][1]["distance"],
                               0.003)


def rotation_y(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


class Register(unittest.TestCase):
    def test_pure_translation_is_undone_exactly(self):
        # tests/sizing/registration_test.cpp PureTranslationIsUndoneExactly: frame 1 sees
        # frame 0's three points shifted 4 mm along its camera x, plus a fourth point.
        a = np.array([[0, 0, 0], [0.03, 0, 0], [0, 0.03, 0]])
        rotation = rotation_y(0.7)
        b = np.vstack([a + rotation @ np.array([0.004, 0, 0]), [0.1, 0.1, 0.1]])
        pose_b = np.eye(4)
        pose_b[:3, :3] = rotation
        result = fvp.register([0, 0, 0, 1, 1, 1, 1], np.vstack([a, b]), {0: np.eye(4), 1: pose_b})
        self.assertEqual(result["fixed_frame"], 1)  # most centroids
        relative = result["offsets"][0] - rotation @ result["offsets"][1]
        np.testing.assert_allclose(relative, rotation @ [0.004, 0, 0], atol=1e-6)
        # Registered positions: the three shared points coincide across the frames.
        np.testing.assert_allclose(result["registered"][:3], result["registered"][3:6], atol=1e-6)

    def test_disc_capture_offsets_are_undone(self):
        # Centroids of disc_capture's discs (flat, seen straight on): a camera displaced by
        # `shift` puts each disc at disc + shift in the world, so its offset is -shift;
        # fixed_frame=True keeps frame 0 (no shift) at zero.
        frames, points, poses = [], [], {}
        for i, (pos, shift) in enumerate(disc_capture.CAMERAS):
            poses[i] = np.eye(4)
            poses[i][:3, 3] = pos
            for k, f in enumerate(disc_capture.FRUITLETS):
                if (i, k) not in disc_capture.MISSED:
                    frames.append(i)
                    points.append(np.array(f[:3]) + shift)
        result = fvp.register(frames, points, poses, fixed_frame=True)
        self.assertEqual(result["fixed_frame"], 0)
        # Within 0.05 mm: the arctan loss of the other discs' pairs (3 cm away) still pulls.
        for i, (_, shift) in enumerate(disc_capture.CAMERAS):
            np.testing.assert_allclose(result["offsets"][i], -np.array(shift), atol=5e-5)

    def test_bad_input(self):
        with self.assertRaises(ValueError):
            fvp.register([0], [[0, 0, 0]], {})  # no pose for frame 0
        with self.assertRaises(ValueError):
            fvp.register([0, 1], [[0, 0, 0]], {0: np.eye(4), 1: np.eye(4)})
        with self.assertRaises(fvp.Error):
            fvp.register([0], [[0, 0, 0]], {0: np.eye(4)}, bound=-1)


class Associate(unittest.TestCase):
    def test_two_fruitlets_seen_in_four_frames(self):
        # tests/sizing/association_test.cpp TwoFruitletsSeenInFourFrames.
        frames, points = [], []
        for f in range(4):
            frames += [f, f]
            points += [[0.001 * f, 0, 0], [0.03 + 0.001 * f, 0, 0]]
        frames.append(1)
        points.append([0.1, 0, 0])  # spurious, alone
        fruitlets = fvp.associate(frames, points)
        np.testing.assert_array_equal(fruitlets, [0, 1] * 4 + [-1])

    def test_clusters_seen_in_fewer_than_min_views_frames_are_dropped(self):
        # tests/sizing/association_test.cpp ClustersSeenInFewerThanThreeFramesAreDropped,
        # and the same fruitlet seen in three frames: kept, unless min_views asks for four.
        np.testing.assert_array_equal(fvp.associate([0, 1], [[0, 0, 0], [0.001, 0, 0]]), [-1, -1])
        three = [[0, 0, 0], [0.001, 0, 0], [0.002, 0, 0]]
        np.testing.assert_array_equal(fvp.associate([0, 1, 2], three), [0, 0, 0])
        np.testing.assert_array_equal(fvp.associate([0, 1, 2], three, min_views=4), [-1, -1, -1])
        # tau below the spacing: no edges, nothing associated.
        np.testing.assert_array_equal(fvp.associate([0, 1, 2], three, tau=0.0009), [-1, -1, -1])


class FitEllipse(unittest.TestCase):
    def disc(self, radius, centre=(40.3, 35.6), shape=(80, 90)):
        rows, cols = np.mgrid[0:shape[0], 0:shape[1]]
        return (cols - centre[0]) ** 2 + (rows - centre[1]) ** 2 <= radius ** 2

    def test_a_disc_of_known_radius(self):
        baseline, d = 0.06, 120.0
        for radius in (12.0, 20.0):
            mask = self.disc(radius)
            disparity = np.where(mask, d, 0).astype(np.float32)
            e = fvp.fit_ellipse(mask, disparity, baseline)
            self.assertAlmostEqual(e["cx"], 40.3, delta=0.1)
            self.assertAlmostEqual(e["cy"], 35.6, delta=0.1)
            self.assertAlmostEqual(e["minor_px"], 2 * radius, delta=0.3)
            self.assertAlmostEqual(e["major_px"], 2 * radius, delta=0.3)
            self.assertAlmostEqual(e["disparity_px"], d)
            self.assertAlmostEqual(e["size_mm"], 1000 * baseline * 2 * radius / d,
                                   delta=0.01 * 1000 * baseline * 2 * radius / d)
            self.assertAlmostEqual(e["fill"], 1.0, delta=0.03)

    def test_labels_statistics_and_tiny_masks(self):
        labels = self.disc(10).astype(np.uint16) + 2 * self.disc(6, centre=(75, 60)).astype(np.uint16)
        disparity = np.full(labels.shape, 100, np.float32)
        second_disc = labels == 2
        disparity[second_disc] = 90 + 0.5 * np.arange(second_disc.sum())
        second = fvp.fit_ellipse(labels, disparity, 0.06, detection=2, statistic="max")
        self.assertAlmostEqual(second["cx"], 75, delta=0.1)
        self.assertAlmostEqual(second["disparity_px"], disparity[labels == 2].max(), places=4)
        self.assertIsNone(fvp.fit_ellipse(self.disc(1), disparity, 0.06))  # 4 pixels: fewer than min_pixels
        self.assertIsNone(fvp.fit_ellipse(self.disc(10), np.zeros_like(disparity), 0.06))
        with self.assertRaises(TypeError):
            fvp.fit_ellipse(labels, disparity, 0.06, tau=0.1)


if __name__ == "__main__":
    unittest.main()
