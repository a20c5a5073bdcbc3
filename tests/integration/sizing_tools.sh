#!/usr/bin/env bash
# The four sizing tools on two hand-made capture folders (written below in
# the docs/design.md#capture-folder format, with pure Python: 16-bit PNG masks, .npy
# disparities). Each folder holds flat discs of known diameter seen by four
# cameras, each frame shifted by a known offset in its camera frame, one
# missed and one spurious detection: registration must undo the offsets,
# association must find every fruitlet, sizes must match the diameters, and
# every tool must take both folders at once.
set -euo pipefail
build=$1 source=$2
tools=$build/tools
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$work" <<'PY'
import os, struct, sys, zlib
root = sys.argv[1]
W, H, F, B = 480, 360, 1000.0, 0.06
CX, CY = (W - 1) / 2, (H - 1) / 2

def png16(path, rows):
    raw = b"".join(b"\0" + struct.pack(">%dH" % W, *r) for r in rows)
    def chunk(kind, data):
        c = kind + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 16, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))

def npy(path, rows):
    header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d), }" % (H, W)
    header += " " * (63 - (len(header) + 10) % 64) + "\n"
    with open(path, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode())
        for r in rows:
            f.write(struct.pack("<%df" % W, *r))

def camera_info(path, name, tx):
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

def capture(name, fruitlets, cameras, missed, spurious):
    # fruitlets: (x, y, z, diameter_mm) world; cameras: (position, shift) with
    # identity rotation; missed: {(frame, fruitlet)}; spurious: {frame: (x, y, z, d_mm)}.
    folder = os.path.join(root, name)
    for sub in ("camera_info", "poses", "masks", "disparities"):
        os.makedirs(os.path.join(folder, sub))
    camera_info(os.path.join(folder, "camera_info/left.yaml"), "left", 0.0)
    camera_info(os.path.join(folder, "camera_info/right.yaml"), "right", -F * B)
    truth = ["fruitlets:"]
    for k, (x, y, z, d) in enumerate(fruitlets):
        truth.append(f"  - {{id: {k}, center: {{x: {x}, y: {y}, z: {z}}}, diameter_mm: {d}, color: purple}}")
    open(os.path.join(folder, "ground_truth.yaml"), "w").write("\n".join(truth) + "\n")
    with open(os.path.join(folder, "offsets.csv"), "w") as f:  # the truth of registration
        f.write("frame,dx,dy,dz\n")
        for i, (_, shift) in enumerate(cameras):
            f.write("%d,%r,%r,%r\n" % ((i,) + tuple(-s for s in shift)))
    for i, (pos, shift) in enumerate(cameras):
        with open(os.path.join(folder, "poses/%06d.yaml" % i), "w") as f:
            f.write(f"translation: {{x: {pos[0]}, y: {pos[1]}, z: {pos[2]}}}\n"
                    "quaternion: {w: 1.0, x: 0.0, y: 0.0, z: 0.0}\n")
        labels = [[0] * W for _ in range(H)]
        disparity = [[0.0] * W for _ in range(H)]
        discs = [f for k, f in enumerate(fruitlets) if (i, k) not in missed]
        if i in spurious:
            discs.append(spurious[i])
        for label, (x, y, z, d) in enumerate(discs, start=1):
            # The disc as this (shifted) camera sees it: camera frame = world - position + shift.
            cx, cy, cz = x - pos[0] + shift[0], y - pos[1] + shift[1], z - pos[2] + shift[2]
            u, v, r = F * cx / cz + CX, F * cy / cz + CY, F * d / 2000.0 / cz
            for row in range(int(v - r) - 1, int(v + r) + 2):
                for col in range(int(u - r) - 1, int(u + r) + 2):
                    if (col - u) ** 2 + (row - v) ** 2 <= r * r:
                        labels[row][col] = label
                        disparity[row][col] = F * B / cz
        png16(os.path.join(folder, "masks/%06d.png" % i), labels)
        npy(os.path.join(folder, "disparities/%06d.npy" % i), disparity)

cams = [((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)), ((0.01, 0.0, 0.0), (0.003, -0.002, 0.001)),
        ((-0.01, 0.005, 0.0), (-0.004, 0.001, 0.0)), ((0.0, -0.01, 0.01), (0.002, 0.004, -0.002))]
capture("a", [(-0.03, 0.0, 0.32, 10.0), (0.0, 0.02, 0.3, 8.0), (0.03, -0.01, 0.31, 13.0)],
        cams, missed={(2, 1)}, spurious={0: (0.0, -0.04, 0.3, 9.0)})
capture("b", [(-0.025, -0.02, 0.3, 12.0), (0.025, -0.02, 0.3, 9.0), (0.0, 0.025, 0.33, 11.0),
              (0.0, 0.0, 0.29, 7.5)], cams, missed={(1, 3)}, spurious={0: (0.04, 0.04, 0.3, 8.0)})
PY

# fvp-register on both folders: offsets undone (frame 0, unshifted, has most
# detections with its spurious one, so it is the fixed frame). The discs are
# flat: their centroids stay on the surface, which is their centre. The truth
# is in frame 0's camera, so offsets are kept in the fixed frame (the mean
# frame would move every position by the frames' mean shift, ~1 mm here).
"$tools/fvp-register" --surface-centroids --fixed-frame "$work/a" "$work/b" > "$work/register.txt"
grep -q "a: " "$work/register.txt" && grep -q "b: " "$work/register.txt"
python3 - "$work" <<'PY'
import csv, os, sys
for name in ("a", "b"):
    folder = os.path.join(sys.argv[1], name)
    got = {int(r["frame"]): r for r in csv.DictReader(open(os.path.join(folder, "registration.csv")))}
    want = {int(r["frame"]): r for r in csv.DictReader(open(os.path.join(folder, "offsets.csv")))}
    assert sorted(got) == sorted(want), (name, sorted(got))
    for frame in want:
        err = max(abs(float(got[frame][k]) - float(want[frame][k])) for k in ("dx", "dy", "dz"))
        assert err < 0.0005, f"{name} frame {frame}: offset error {err} m"
    rows = list(csv.DictReader(open(os.path.join(folder, "centroids.csv"))))
    assert len(rows) == {"a": 12, "b": 16}[name], (name, len(rows))
PY

# fvp-associate: every true fruitlet is one cluster; the spurious disc is dropped.
"$tools/fvp-associate" "$work/a" "$work/b" | tee "$work/associate.txt"
grep -q "a: 3 fruitlets from 12 detections (1 dropped)" "$work/associate.txt"
grep -q "b: 4 fruitlets from 16 detections (1 dropped)" "$work/associate.txt"

# fvp-size then fvp-eval on both: sizes within 1.5% of the diameters, all matched.
"$tools/fvp-size" "$work/a" "$work/b" > "$work/size.txt"
for name in a b; do
  test -s "$work/$name/ellipses.csv" && test -s "$work/$name/sizes.csv"
done
"$tools/fvp-eval" "$work/a" "$work/b" | tee "$work/eval.txt"
grep -q "pooled over 2 captures: MP 100.0%" "$work/eval.txt"
# The discs' registered centroids are their true centres (offsets undone).
centre_mm=$(sed -n 's/.*matched centres \([0-9.]*\) mm from the truth.*/\1/p' "$work/eval.txt")
python3 -c "import sys; assert float(sys.argv[1]) < 0.1, sys.argv[1]" "$centre_mm"
python3 - "$work" <<'PY'
import json, os, sys
for name, gt in (("a", 3), ("b", 4)):
    m = json.load(open(os.path.join(sys.argv[1], name, "metrics.json")))
    assert m["gt"] == gt and m["matched"] == gt and m["spurious"] == 0, m
    assert m["mape"] < 1.5 and m["mae_mm"] < 0.15, m
    svg = open(os.path.join(sys.argv[1], name, "sizes.svg")).read()
    assert svg.count('<circle class="match"') == gt and "R\u00b2 = " in svg
PY

# fvp-size on fresh copies with --out: the earlier steps run by themselves,
# each capture gets OUT/<name>/, and the capture folders are left untouched.
mkdir "$work/fresh"
for name in a b; do
  cp -r "$work/$name" "$work/fresh/$name"
  rm "$work/fresh/$name/"{centroids,registration,associations,ellipses,sizes}.csv "$work/fresh/$name/metrics.json" "$work/fresh/$name/sizes.svg"
done
"$tools/fvp-size" --out "$work/out" --disparity max --final median --surface-centroids \
  "$work/fresh/a" "$work/fresh/b" > /dev/null
for name in a b; do
  for table in centroids registration associations ellipses sizes; do
    test -s "$work/out/$name/$table.csv" || { echo "missing $work/out/$name/$table.csv"; exit 1; }
  done
  test ! -e "$work/fresh/$name/sizes.csv"
done
"$tools/fvp-eval" --out "$work/out" --pooled "$work/pooled" "$work/fresh/a" "$work/fresh/b" > /dev/null
test -s "$work/out/a/metrics.json" && test -s "$work/pooled/metrics.json" && test -s "$work/pooled/sizes.svg"

# A failing folder is reported and skipped; the exit code is 1 at the end.
mkdir "$work/broken"
set +e
"$tools/fvp-size" "$work/a" "$work/broken" > "$work/out.txt" 2> "$work/err.txt"
rc=$?
set -e
[ "$rc" = 1 ] || { echo "expected exit 1, got $rc"; cat "$work/err.txt"; exit 1; }
grep -q "1 of 2 failed" "$work/err.txt"
grep -q "a: 3 fruitlets sized" "$work/out.txt"
set +e
"$tools/fvp-eval" "$work/fresh/a" > /dev/null 2> "$work/err.txt"; rc=$?
set -e
[ "$rc" = 1 ] && grep -q "sizes.csv" "$work/err.txt" || { echo "fvp-eval without sizes.csv: rc $rc"; cat "$work/err.txt"; exit 1; }

for tool in fvp-register fvp-associate fvp-size fvp-eval; do
  "$tools/$tool" --help | grep -q "usage: $tool"
  set +e; "$tools/$tool" --no-such-option "$work/a" > /dev/null 2>&1; rc=$?; set -e
  [ "$rc" = 2 ] || { echo "$tool: bad usage should exit 2, got $rc"; exit 1; }
  set +e; "$tools/$tool" > /dev/null 2>&1; rc=$?; set -e
  [ "$rc" = 2 ] || { echo "$tool: no folder should exit 2, got $rc"; exit 1; }
done
set +e; "$tools/fvp-size" --final biggest "$work/a" > /dev/null 2>&1; rc=$?; set -e
[ "$rc" = 2 ] || { echo "fvp-size --final biggest should exit 2, got $rc"; exit 1; }
echo "sizing tool checks passed"
