#!/usr/bin/env bash
# The bad-input matrix (issue 21, docs/input-limits.md): for each tool and
# reader, each class of bad input (non-finite and out-of-range numbers,
# overflowing integers, lying headers, truncated files, duplicates, missing
# streams, bad flags, non-regular outputs) must give the documented exit code
# (1 bad input, 2 bad usage), exactly one line on stderr naming the file (or
# the flag), and leave every file already in the case's folder unchanged.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"
HANDMADE=$SOURCE/tests/data/capture_handmade
cases=0

# fresh NAME: a copy of the hand-made capture folder in $WORK/NAME.
fresh() {
  rm -rf "${WORK:?}/$1"
  cp -r "$HANDMADE" "$WORK/$1"
  echo "$WORK/$1"
}

snapshot() {  # every file (and FIFO) under $1 with its checksum or type
  (cd "$1" && find . -type f -print0 | sort -z | xargs -0 -r sha1sum
   find . ! -type f ! -type d | sort | sed 's/^/special /')
}

# expect RC WORDS FOLDER -- COMMAND...: exit code RC, one stderr line holding
# WORDS, nothing under FOLDER changed and no temporary file left behind.
expect() {
  local rc_want=$1 words=$2 folder=$3
  shift 4
  cases=$((cases + 1))
  snapshot "$folder" > "$WORK/before"
  set +e
  timeout 60 "$@" > "$WORK/out" 2> "$WORK/err"
  local rc=$?
  set -e
  local what="case $cases ($*)"
  [ "$rc" = "$rc_want" ] || fail "$what: exit $rc, expected $rc_want: $(cat "$WORK/err")"
  [ "$(wc -l < "$WORK/err")" = 1 ] || fail "$what: stderr is not one line:$(printf '\n'; cat "$WORK/err")"
  grep -qF -- "$words" "$WORK/err" || fail "$what: message lacks '$words': $(cat "$WORK/err")"
  snapshot "$folder" > "$WORK/after"
  [ -z "$(comm -23 "$WORK/before" "$WORK/after")" ] ||
    fail "$what: changed files: $(comm -23 "$WORK/before" "$WORK/after")"
  ! grep -q '\.tmp' "$WORK/after" || fail "$what: left a temporary file"
}

info=$TOOLS/fvp-info

# --- camera_info: non-finite, zero, overflowing, duplicate keys; blame the right file.
# camera_case FILE SED WORDS: FILE of a fresh capture edited by SED must be named with WORDS.
camera_case() {
  local c
  c=$(fresh cam)
  sed -i "$2" "$c/camera_info/$1"
  expect 1 "cam/camera_info/$1$3" "$c" -- "$info" "$c"
}
camera_case left.yaml 's/data: \[1740, 0, 3.5/data: [.inf, 0, 3.5/' \
  ": 'camera_matrix' holds a value that is not finite"
camera_case left.yaml '/projection_matrix/,$ s/data: \[1740/data: [0/' \
  ": projection_matrix: fx and fy must be positive"
camera_case right.yaml '/projection_matrix/,$ s/-104.4/.nan/' ": 'projection_matrix'"
camera_case left.yaml 's/image_width: 8/image_width: 99999999999999999999/' ": key 'image_width'"
camera_case left.yaml 's/image_width: 8/image_width: 30000/; s/image_height: 6/image_height: 30000/' \
  ": image size 30000x30000"
camera_case left.yaml '$ a image_width: 9' ": duplicate key 'image_width'"

# --- attention.yaml and poses.
c=$(fresh att)
printf 'center: {x: .nan, y: 0, z: 1.2}\nradius: 0.06\n' > "$c/attention.yaml"
expect 1 "att/attention.yaml: key 'x' is not a finite number" "$c" -- "$info" "$c"
for radius in .inf 1e300 -0.06 0; do
  printf 'center: {x: 0, y: 0, z: 1.2}\nradius: %s\n' "$radius" > "$c/attention.yaml"
  expect 1 "att/attention.yaml: key 'radius'" "$c" -- "$info" "$c"
done
printf 'center: {x: 1e308, y: 0, z: 1.2}\nradius: 0.06\n' > "$c/attention.yaml"
expect 1 "att/attention.yaml: center lies farther than 1000 m" "$c" -- "$info" "$c"
c=$(fresh pose)
printf 'translation: {x: 1e999, y: 0, z: 0}\nquaternion: {w: 1, x: 0, y: 0, z: 0}\n' > "$c/poses/000001.yaml"
expect 1 "pose/poses/000001.yaml: key 'x'" "$c" -- "$info" "$c"

# --- rasters: lying or huge headers, truncation, missing streams.
c=$(fresh raster)
python3 - "$c/masks/000000.png" <<'PY'
import struct, sys, zlib
def chunk(kind, data):
    c = kind + data
    return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xffffffff)
# 30000 x 30000 16-bit grey in a few kilobytes: rows of zeros compress well.
row = b"\0" * (1 + 2 * 30000)
z = zlib.compressobj(9)
data = b"".join(z.compress(row) for _ in range(200)) + z.flush()
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 30000, 30000, 16, 0, 0, 0, 0))
                             + chunk(b"IDAT", data) + chunk(b"IEND", b""))
PY
expect 1 "raster/masks/000000.png: image header declares more than 16384 pixels a side" "$c" -- "$info" "$c"
c=$(fresh raster)
head -c 60 "$HANDMADE/images/left/000001.png" > "$c/images/left/000001.png"
expect 1 "raster/images/left/000001.png: not a readable image" "$c" -- "$info" "$c"
c=$(fresh raster)
python3 - "$c/disparities/000000.npy" <<'PY'
import sys
b = open(sys.argv[1], "rb").read()
open(sys.argv[1], "wb").write(b + b"\0" * 16)  # data longer than the header's shape
PY
expect 1 "raster/disparities/000000.npy: overlong .npy data" "$c" -- "$info" "$c"
c=$(fresh raster)
python3 - "$c/disparities/000000.npy" <<'PY'
import sys
b = open(sys.argv[1], "rb").read()
open(sys.argv[1], "wb").write(b.replace(b"(6, 8)", b"(6, 9)"))  # shape claims more than the data
PY
expect 1 "raster/disparities/000000.npy: truncated .npy data" "$c" -- "$info" "$c"
c=$(fresh raster)
python3 - "$c/disparities/000000.npy" <<'PY'
import sys
b = open(sys.argv[1], "rb").read()
open(sys.argv[1], "wb").write(b.replace(b"(6, 8)", b"(99999999999, 8)"[:6]))
PY
expect 1 "raster/disparities/000000.npy" "$c" -- "$info" "$c"
c=$(fresh raster)
rm "$c/disparities/000001.png"
expect 1 "raster/disparities/000001.tiff: frame 000001 is missing from disparities" "$c" -- "$info" "$c"

# --- flags: non-finite, out of range, overflowing; exit 2 and nothing written.
c=$(fresh flags)
expect 2 "--hsv-threshold wants a finite number, not 'nan'" "$c" -- "$TOOLS/fvp-segment" "$c" --hsv-threshold nan
expect 2 "--eps must be" "$c" -- "$TOOLS/fvp-segment" "$c" --eps -1
for n in 1048576 7 0; do
  expect 2 "SGBM: the number of disparities must be a multiple of 16 in [16, 1024], not $n" "$c" -- \
    "$TOOLS/fvp-disparity" "$c" --num-disparities "$n"
done
expect 2 "--min-radius must be in (0, 10], not '1e300'" "$c" -- "$TOOLS/fvp-target" "$c" --min-radius 1e300
expect 2 "--radius wants a finite number" "$c" -- "$TOOLS/fvp-target" "$c" --radius inf
expect 2 "--tau wants a finite number" "$c" -- "$TOOLS/fvp-associate" "$c" --tau nan
expect 2 "--tau must be" "$c" -- "$TOOLS/fvp-size" "$c" --tau 0
expect 2 "--bound must be" "$c" -- "$TOOLS/fvp-register" "$c" --bound 0
expect 2 "--max-iterations wants an integer" "$c" -- "$TOOLS/fvp-register" "$c" --max-iterations 99999999999999999999
expect 2 "--gate must be" "$c" -- "$TOOLS/fvp-eval" "$c" --gate 0
expect 2 "--min-views must be" "$c" -- "$TOOLS/fvp-size" "$c" --min-views 0
expect 2 "--stride must be" "$c" -- "$TOOLS/fvp-map" "$c" --stride 4294967297
expect 2 "--fine-resolution must be" "$c" -- "$TOOLS/fvp-map" "$c" --fine-resolution 1e-300
expect 2 "--samples wants an integer" "$c" -- "$TOOLS/fvp-workspace" --urdf "$SOURCE/data/robots/ur5_slider.urdf" \
  -o "$c/w.bt" --samples 99999999999999999999
expect 2 "--samples must be" "$c" -- "$TOOLS/fvp-workspace" --urdf "$SOURCE/data/robots/ur5_slider.urdf" \
  -o "$c/w.bt" --samples 2000000000
expect 2 "--capture-latency wants a finite number, not 'nan'" "$c" -- "$TOOLS/fvp-run" \
  --scene "$SOURCE/data/scenes/default.yaml" -o "$c/run" --capture-latency nan
expect 2 "--budget must be" "$c" -- "$TOOLS/fvp-run" --scene "$SOURCE/data/scenes/default.yaml" \
  -o "$c/run" --budget 1e300
expect 2 "--seed wants an integer" "$c" -- "$TOOLS/fvp-sim-scene" --seed 1e3 -o "$c/s.yaml"

# --- outputs: an existing non-regular file is refused, and stays what it was.
o=$WORK/outputs
mkdir -p "$o"
mkfifo "$o/fifo"
expect 1 "outputs/fifo: exists and is not a regular file" "$o" -- "$TOOLS/fvp-sim-scene" --seed 1 -o "$o/fifo"
[ -p "$o/fifo" ] || fail "the FIFO was replaced"
mkdir "$o/folder.yaml"
expect 1 "outputs/folder.yaml: exists and is not a regular file" "$o" -- "$TOOLS/fvp-sim-scene" --seed 1 -o "$o/folder.yaml"

# --- sizing tables and ground truth: non-finite, negative, duplicate, header-only.
t=$(fresh tables)
cat > "$t/ground_truth.yaml" <<'YAML'
fruitlets:
  - {id: 0, center: {x: 0.0, y: 0.0, z: 1.2}, diameter_mm: 10.0}
  - {id: 1, center: {x: 0.02, y: 0.0, z: 1.2}, diameter_mm: 12.0}
YAML
sizes() {  # sizes ROW...: a sizes.csv with these rows
  { echo "fruitlet,size_mm,views,frame,detection,x,y,z"; printf '%s\n' "$@"; } > "$t/sizes.csv"
}
sizes "0,10.1,3,0,1,0,0,1.2" "1,nan,3,0,2,0.02,0,1.2"
expect 1 "tables/sizes.csv: line 3, column 'size_mm': not a finite number: 'nan'" "$t" -- "$TOOLS/fvp-eval" "$t"
sizes "0,inf,3,0,1,0,0,1.2"
expect 1 "tables/sizes.csv: line 2, column 'size_mm'" "$t" -- "$TOOLS/fvp-eval" "$t"
sizes "0,-10,3,0,1,0,0,1.2"
expect 1 "tables/sizes.csv: line 2, column 'size_mm': must be in (0, 1000], not -10" "$t" -- "$TOOLS/fvp-eval" "$t"
sizes "0,10,3,0,1,0,0,1.2" "0,11,3,1,1,0,0,1.2"
expect 1 "tables/sizes.csv: line 3: a second row for fruitlet 0" "$t" -- "$TOOLS/fvp-eval" "$t"
sizes "0,10,3,0,1,1e308,0,1.2"
expect 1 "tables/sizes.csv: line 2, column 'x'" "$t" -- "$TOOLS/fvp-eval" "$t"
sizes "0,10,3,99999999999,1,0,0,1.2"
expect 1 "tables/sizes.csv: line 2, column 'frame'" "$t" -- "$TOOLS/fvp-eval" "$t"
sizes "0,10.1,3,0,1,0,0,1.2"
for d in .inf -12 .nan; do
  sed -i "s/diameter_mm: [^}]*}/diameter_mm: $d}/" "$t/ground_truth.yaml"
  expect 1 "tables/ground_truth.yaml: key 'diameter_mm'" "$t" -- "$TOOLS/fvp-eval" "$t"
done

t=$(fresh assoc)
centroids() {
  { echo "frame,detection,x,y,z,points"; printf '%s\n' "$@"; } > "$t/centroids.csv"
}
centroids "0,1,0,0,1.2,50" "1,1,nan,0,1.2,50"
expect 1 "assoc/centroids.csv: line 3, column 'x': not a finite number" "$t" -- "$TOOLS/fvp-register" "$t"
centroids "0,1,0,0,1.2,50" "1,1,1e308,0,1.2,50"
expect 1 "assoc/centroids.csv: line 3, column 'x': must be in [-10000, 10000]" "$t" -- "$TOOLS/fvp-register" "$t"
centroids "0,1,0,0,1.2,50" "0,1,0,0,1.2,50"
expect 1 "assoc/centroids.csv: line 3: a second row for frame 0, detection 1" "$t" -- "$TOOLS/fvp-register" "$t"
centroids "0,1,0,0,1.2,50" "1,1,0.001,0,1.2,50"
echo "frame,dx,dy,dz" > "$t/registration.csv"
expect 1 "assoc/registration.csv: no offset for frame 0" "$t" -- "$TOOLS/fvp-associate" "$t"
printf 'frame,dx,dy,dz
0,0,0,0
1,inf,0,0
' > "$t/registration.csv"
expect 1 "assoc/registration.csv: line 3, column 'dx'" "$t" -- "$TOOLS/fvp-associate" "$t"
printf 'frame,dx,dy,dz
0,0,0,0
1,0,0,0
' > "$t/registration.csv"
printf 'frame,detection,fruitlet
0,1,0
0,1,0
1,1,0
' > "$t/associations.csv"
expect 1 "assoc/associations.csv: line 3: a second row for frame 0, detection 1" "$t" -- "$TOOLS/fvp-size" "$t"

# --- maps: Attention Regions the octree keys cannot hold; damaged .ot files.
m=$(fresh map)
printf 'center: {x: 100, y: 0, z: 1.2}
radius: 0.06
' > "$m/far.yaml"
expect 1 "map/far.yaml: the Attention Region" "$m" -- "$TOOLS/fvp-map" "$m" --attention "$m/far.yaml" -o "$m/m"
printf 'center: {x: 0, y: 0, z: 1.2}
radius: 5
' > "$m/big.yaml"
expect 1 "map/big.yaml: the Attention Region (radius 5 m) holds" "$m" -- "$TOOLS/fvp-map" "$m" --attention "$m/big.yaml" -o "$m/m"
"$TOOLS/fvp-map" "$m" -o "$m/map" 2> /dev/null
plan() { echo "$TOOLS/fvp-plan" "$m/map" --attention "$m/attention.yaml" --pose "$m/poses/000000.yaml" -o "$m/v.csv"; }
cp "$m/map/fine.ot" "$m/fine.good"
head -c "$(( $(stat -c %s "$m/fine.good") - 7 ))" "$m/fine.good" > "$m/map/fine.ot"
expect 1 "map/map/fine.ot: truncated OctoMap data" "$m" -- $(plan)
sed -n '1,/^data$/p' "$m/fine.good" > "$m/map/fine.ot"
expect 1 "map/map/fine.ot: truncated OctoMap data" "$m" -- $(plan)
sed 's/^id RoiOcTree$/id OcTree/' "$m/fine.good" > "$m/map/fine.ot"
expect 1 "map/map/fine.ot: holds an octree of type OcTree, expected RoiOcTree" "$m" -- $(plan)
sed 's/^res .*/res nan/' "$m/fine.good" > "$m/map/fine.ot"
expect 1 "map/map/fine.ot: OctoMap header: bad resolution 'nan'" "$m" -- $(plan)
cp "$m/fine.good" "$m/map/fine.ot"
sed -i '/center:/,/z:/ s/x: .*/x: 100/' "$m/map/map.yaml"
grep -q "x: 100" "$m/map/map.yaml" || fail "map.yaml has no attention centre to move"
expect 1 "map/map/map.yaml: the Attention Region" "$m" -- $(plan)

# --- planner configs: non-finite and unbounded values.
p=$WORK/planner
mkdir -p "$p"
sed 's/alpha: .*/alpha: .nan/' "$SOURCE/data/configs/fvp.yaml" > "$p/nan.yaml"
grep -q "alpha: .nan" "$p/nan.yaml" || fail "fvp.yaml has no alpha to corrupt"
expect 1 "planner/nan.yaml: key 'alpha' is not a finite number" "$p" -- \
  "$TOOLS/fvp-run" --scene "$SOURCE/data/scenes/default.yaml" --planner "$p/nan.yaml" -o "$p/run"
sed 's/points_per_target: .*/points_per_target: 2000000000/' "$SOURCE/data/configs/fvp.yaml" > "$p/huge.yaml"
grep -q "points_per_target: 2000000000" "$p/huge.yaml" || fail "fvp.yaml has no points_per_target"
expect 1 "planner/huge.yaml: 'points_per_target' must be in [1, 100000]" "$p" -- \
  "$TOOLS/fvp-run" --scene "$SOURCE/data/scenes/default.yaml" --planner "$p/huge.yaml" -o "$p/run"

echo "bad-input matrix: $cases cases passed"
