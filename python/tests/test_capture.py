"""fvp.CaptureFolder and fvp.Error against the files of tests/data/capture_handmade,
read here independently (YAML text, NumPy, Pillow)."""

import os
import re
import shutil
import tempfile
import unittest

import numpy as np
from PIL import Image

import fvp

SOURCE = os.environ.get("FVP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "../.."))
HANDMADE = os.path.join(SOURCE, "tests/data/capture_handmade")


def yaml_numbers(path, key):
    """The numbers of `key: {...}` or `data: [...]` after `key` in a small YAML file."""
    with open(path) as f:
        text = f.read()
    block = re.search(key + r":[^\[{]*[\[{]([^\]}]*)", text).group(1)
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", block)]


def rotation_of(w, x, y, z):
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class HandmadeCapture(unittest.TestCase):
    def setUp(self):
        self.capture = fvp.CaptureFolder(HANDMADE)

    def test_frame_ids_are_the_file_names(self):
        ids = sorted({int(name[:6]) for name in os.listdir(os.path.join(HANDMADE, "poses"))})
        self.assertEqual(self.capture.frame_ids, ids)

    def test_camera_is_camera_info(self):
        left = os.path.join(HANDMADE, "camera_info/left.yaml")
        right = os.path.join(HANDMADE, "camera_info/right.yaml")
        p = yaml_numbers(left, "projection_matrix")
        p_right = yaml_numbers(right, "projection_matrix")
        camera = self.capture.camera
        self.assertEqual((camera.fx, camera.cx, camera.fy, camera.cy), (p[0], p[2], p[5], p[6]))
        self.assertAlmostEqual(camera.baseline, -p_right[3] / p_right[0], places=12)
        with open(left) as f:
            text = f.read()
        self.assertEqual(camera.width, int(re.search(r"image_width: (\d+)", text).group(1)))
        self.assertEqual(camera.height, int(re.search(r"image_height: (\d+)", text).group(1)))

    def test_pose_is_the_yaml_translation_and_normalised_quaternion(self):
        for frame in self.capture.frame_ids:
            path = os.path.join(HANDMADE, "poses/%06d.yaml" % frame)
            t = yaml_numbers(path, "translation")
            w, x, y, z = yaml_numbers(path, "quaternion")
            pose = self.capture.pose(frame)
            self.assertEqual(pose.shape, (4, 4))
            self.assertEqual(pose.dtype, np.float64)
            np.testing.assert_allclose(pose[:3, 3], t, atol=1e-12)
            np.testing.assert_allclose(pose[:3, :3], rotation_of(w, x, y, z), atol=1e-12)
            np.testing.assert_array_equal(pose[3], [0, 0, 0, 1])

    def test_images_come_back_with_their_shape_dtype_and_pixels(self):
        camera = self.capture.camera
        for frame in self.capture.frame_ids:
            image = self.capture.left_image(frame)
            self.assertEqual(image.shape, (camera.height, camera.width, 3))
            self.assertEqual(image.dtype, np.uint8)
            expected = np.array(Image.open(os.path.join(HANDMADE, "images/left/%06d.png" % frame))
                                .convert("RGB"))
            np.testing.assert_array_equal(image, expected)
            self.assertFalse(image.flags.owndata)  # a view on the decoded buffer

            mask = self.capture.mask(frame)
            self.assertEqual(mask.shape, (camera.height, camera.width))
            self.assertEqual(mask.dtype, np.uint16)
            np.testing.assert_array_equal(
                mask, np.array(Image.open(os.path.join(HANDMADE, "masks/%06d.png" % frame))))
            self.assertTrue(mask.flags.c_contiguous and not mask.flags.owndata)

    def test_disparities_from_npy_and_png(self):
        npy = np.load(os.path.join(HANDMADE, "disparities/000000.npy"))
        expected = np.where(np.isfinite(npy) & (npy > 0), npy, 0).astype(np.float32)
        got = self.capture.disparity(0)
        self.assertEqual(got.dtype, np.float32)
        np.testing.assert_array_equal(got, expected)
        png = np.array(Image.open(os.path.join(HANDMADE, "disparities/000001.png")))
        np.testing.assert_allclose(self.capture.disparity(1), png / 256.0, rtol=0, atol=1e-6)


class Errors(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.work)

    def test_a_missing_folder_raises_fvp_error_naming_it(self):
        missing = os.path.join(self.work, "no-such-capture")
        with self.assertRaises(fvp.Error) as caught:
            fvp.CaptureFolder(missing)
        self.assertIsInstance(caught.exception, RuntimeError)
        self.assertIn(missing, str(caught.exception))
        self.assertEqual(caught.exception.path, missing)

    def test_a_corrupt_file_raises_fvp_error_with_the_tools_line(self):
        folder = os.path.join(self.work, "capture")
        shutil.copytree(HANDMADE, folder)
        bad = os.path.join(folder, "masks/000001.png")
        with open(bad, "wb") as f:
            f.write(b"not a png")
        capture = fvp.CaptureFolder(folder)
        with self.assertRaises(fvp.Error) as caught:
            capture.mask(1)
        self.assertEqual(caught.exception.path, bad)
        self.assertEqual(str(caught.exception), bad + ": " + caught.exception.problem)
        self.assertNotIn("\n", str(caught.exception))
        np.testing.assert_array_equal(capture.mask(0).shape, (6, 8))  # the rest still reads

    def test_a_bad_pose_matrix_is_a_value_error(self):
        capture = fvp.CaptureFolder.create(os.path.join(self.work, "new"),
                                           fvp.StereoCamera(100, 100, 3.5, 2.5, 8, 6, 0.06))
        with self.assertRaises(ValueError):
            capture.write_pose(0, np.diag([2.0, 1, 1, 1]))


class WrittenCapture(unittest.TestCase):
    """What the write_* methods write reads back, with Pillow, as what was given."""

    def test_round_trip(self):
        work = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, work)
        camera = fvp.StereoCamera(100.0, 100.0, 3.5, 2.5, 8, 6, 0.05)
        capture = fvp.CaptureFolder.create(os.path.join(work, "c"), camera)
        rng = np.random.default_rng(1)
        rgb = rng.integers(0, 256, (6, 8, 3), dtype=np.uint8)
        mask = rng.integers(0, 4, (6, 8)).astype(np.uint16)
        disparity = rng.uniform(1, 30, (6, 8)).astype(np.float32)
        pose = np.eye(4)
        pose[:3, :3] = rotation_of(0.9, 0.1, -0.3, 0.2)
        pose[:3, 3] = [0.1, -0.4, 1.3]
        capture.write_left_image(3, rgb)
        capture.write_mask(3, mask)
        capture.write_disparity(3, disparity)
        capture.write_pose(3, pose)
        np.testing.assert_array_equal(
            np.array(Image.open(os.path.join(work, "c/images/left/000003.png"))), rgb)
        np.testing.assert_array_equal(
            np.array(Image.open(os.path.join(work, "c/masks/000003.png"))), mask)
        reopened = fvp.CaptureFolder(os.path.join(work, "c"))
        self.assertEqual(reopened.frame_ids, [3])
        np.testing.assert_array_equal(reopened.disparity(3), disparity)
        np.testing.assert_allclose(reopened.pose(3), pose, atol=1e-9)
        self.assertEqual(reopened.camera.baseline, 0.05)


if __name__ == "__main__":
    unittest.main()
