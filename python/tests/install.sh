#!/usr/bin/env bash
# After `cmake --install` into a fresh prefix, `import fvp` works from
# <prefix>/lib/python3/dist-packages (the installed libraries, not the build
# tree's), and fvp.size_folder equals the installed fvp-size, size for size.
#   install.sh BUILD PYTHON PACKAGE_DIR (relative to the prefix)
set -euo pipefail
build=$1 python=$2 package_dir=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/$package_dir/fvp/__init__.pyi"
cd "$work"
env -u LD_LIBRARY_PATH PYTHONPATH="$work/prefix/$package_dir:$here" PREFIX="$work/prefix" \
  "$python" -B - <<'PY'
import csv, os, subprocess
import disc_capture, fvp

prefix = os.environ["PREFIX"]
assert fvp.__file__.startswith(prefix), fvp.__file__
maps = open("/proc/self/maps").read()
libs = {line.split()[-1] for line in maps.splitlines() if "libfvp_" in line}
assert libs and all(lib.startswith(prefix) for lib in libs), libs
disc_capture.write("discs")
subprocess.run([os.path.join(prefix, "bin/fvp-size"), "--out", "tool", "discs"], check=True,
               stdout=subprocess.DEVNULL)
expected = [{k: (float(v) if k in ("size_mm", "x", "y", "z", "se_mm") else int(v))
             for k, v in r.items()}
            for r in csv.DictReader(open("tool/sizes.csv"))]
sizes = fvp.size_folder("discs")
assert sizes == expected and len(sizes) == 3, (sizes, expected)
print("installed fvp: %d sizes equal fvp-size's" % len(sizes))
PY
