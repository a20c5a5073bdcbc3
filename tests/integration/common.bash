# Sourced by the integration scripts with their arguments (the build tree, the
# source tree): BUILD, SOURCE, TOOLS, a scratch folder WORK removed on exit,
# and fail MESSAGE.
set -euo pipefail
BUILD=$1
SOURCE=${2:-}
TOOLS=$BUILD/tools
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
