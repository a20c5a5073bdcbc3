"""A hand-made capture folder of flat discs with known diameters: masks (16-bit
PNG) and disparities (.npy) drawn here with NumPy and Pillow, poses written as
YAML, so the tests know every answer independently of fvp's sizing. Only
camera_info is written by fvp (CaptureFolder.create).

Each camera looks along +z with identity rotation; each frame's camera is
displaced by a known `shift` (camera frame) that registration must undo.
"""

import os

import numpy as np
from PIL import Image

import fvp

W, H, F, B = 480, 360, 1000.0, 0.06
CX, CY = (W - 1) / 2, (H - 1) / 2

# (x, y, z, diameter_mm), world = camera frame of an unshifted camera at the origin.
FRUITLETS = [(-0.03, 0.0, 0.32, 10.0), (0.0, 0.02, 0.3, 8.0), (0.03, -0.01, 0.31, 13.0)]
CAMERAS = [((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)), ((0.01, 0.0, 0.0), (0.003, -0.002, 0.001)),
           ((-0.01, 0.005, 0.0), (-0.004, 0.001, 0.0)), ((0.0, -0.01, 0.01), (0.002, 0.004, -0.002))]
MISSED = {(2, 1)}  # (frame, fruitlet) not detected
SPURIOUS = {0: (0.0, -0.04, 0.3, 9.0)}  # frame -> a disc seen in that frame only


def write(folder):
    """Writes the capture into `folder` (created) with its ground_truth.yaml."""
    fvp.CaptureFolder.create(folder, fvp.StereoCamera(F, F, CX, CY, W, H, B))
    for sub in ("poses", "masks", "disparities"):
        os.makedirs(os.path.join(folder, sub), exist_ok=True)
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

