"""A hand-made capture folder of flat discs with known diameters, written with
NumPy and Pillow only (16-bit PNG masks, .npy disparities, camera_info and pose
YAML), so the tests know every answer independently of fvp.

Each camera looks along +z with identity rotation; each frame's camera is
displaced by a known `shift` (camera frame) that registration must undo.
"""

import os

import numpy as np
from PIL import Image

W, H, F, B = 480, 360, 1000.0, 0.06
CX, CY = (W - 1) / 2, (H - 1) / 2

# (x, y, z, diameter_mm), world = camera frame of an unshifted camera at the origin.
FRUITLETS = [(-0.03, 0.0, 0.32, 10.0), (0.0, 0.02, 0.3, 8.0), (0.03, -0.01, 0.31, 13.0)]
CAMERAS = [((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)), ((0.01, 0.0, 0.0), (0.003, -0.002, 0.001)),
           ((-0.01, 0.005, 0.0), (-0.004, 0.001, 0.0)), ((0.0, -0.01, 0.01), (0.002, 0.004, -0.002))]
MISSED = {(2, 1)}  # (frame, fruitlet) not detected
SPURIOUS = {0: (0.0, -0.04, 0.3, 9.0)}  # frame -> a disc seen in that frame only


def _camera_info(path, name, tx):
    k = [F, 0, CX, 0, F, CY, 0, 0, 1]
    p = [F, 0, CX, tx, 0, F, CY, 0, 0, 0, 1, 0]
    fmt = lambda v: "[" + ", ".join(repr(float(x)) for x in v) + "]"
    with open(path, "w") as f:
        f.write(f"image_width: {W}\nimage_height: {H}\ncamera_name: {name}\n"
                f"camera_matrix:\n  rows: 3\n  cols: 3\n  data: {fmt(k)}\n"
                "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n"
                "  data: [0, 0, 0, 0, 0]\nrectification_matrix:\n  rows: 3\n  cols: 3\n"
                "  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                f"projection_matrix:\n  rows: 3\n  cols: 4\n  data: {fmt(p)}\n")


def write(folder):
    """Writes the capture into `folder` (created) with its ground_truth.yaml."""
    for sub in ("camera_info", "poses", "masks", "disparities"):
        os.makedirs(os.path.join(folder, sub))
    _camera_info(os.path.join(folder, "camera_info/left.yaml"), "left", 0.0)
    _camera_info(os.path.join(folder, "camera_info/right.yaml"), "right", -F * B)
    with open(os.path.join(folder, "ground_truth.yaml"), "w") as f:
        f.write("fruitlets:\n")
        for k, (x, y, z, d) in enumerate(FRUITLETS):
            f.write(f"  - {{id: {k}, center: {{x: {x}, y: {y}, z: {z}}}, diameter_mm: {d}, "
                    "color: purple}\n")
    rows, cols = np.mgrid[0:H, 0:W]
    for i, (pos, shift) in enumerate(CAMERAS):
        with open(os.path.join(folder, "poses/%06d.yaml" % i), "w") as f:
            f.write(f"translation: {{x: {pos[0]}, y: {pos[1]}, z: {pos[2]}}}\n"
                    "quaternion: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}\n")
        labels = np.zeros((H, W), np.uint16)
        disparity = np.zeros((H, W), np.float32)
        discs = [d for k, d in enumerate(FRUITLETS) if (i, k) not in MISSED]
        if i in SPURIOUS:
            discs.append(SPURIOUS[i])
        for label, (x, y, z, d) in enumerate(discs, start=1):
            # The disc as this shifted camera sees it: camera = world - position + shift.
            cx, cy, cz = (x - pos[0] + shift[0], y - pos[1] + shift[1], z - pos[2] + shift[2])
            u, v, r = F * cx / cz + CX, F * cy / cz + CY, F * d / 2000.0 / cz
            inside = (cols - u) ** 2 + (rows - v) ** 2 <= r * r
            labels[inside] = label
            disparity[inside] = F * B / cz
        Image.fromarray(labels).save(os.path.join(folder, "masks/%06d.png" % i))
        np.save(os.path.join(folder, "disparities/%06d.npy" % i), disparity)


def detections_per_frame():
    """The number of discs each frame sees."""
    return [len(FRUITLETS) - sum((i, k) in MISSED for k in range(len(FRUITLETS))) + (i in SPURIOUS)
            for i in range(len(CAMERAS))]
