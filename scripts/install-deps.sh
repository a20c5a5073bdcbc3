#!/usr/bin/env bash
# Installs every Debian package fvp needs to build and test. Idempotent: a
# package already installed is skipped, and apt-get runs only when something is
# missing. Non-interactive; uses sudo when not run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3
  libeigen3-dev libyaml-cpp-dev libopencv-dev
  libembree-dev libapriltag-dev liboctomap-dev
  liburdfdom-dev libfcl-dev libompl-dev
  # OMPL's CMake config needs these Boost libraries too.
  libboost-filesystem-dev libboost-serialization-dev libboost-system-dev libboost-graph-dev
  libceres-dev libgtest-dev libgmock-dev libbenchmark-dev
  # The single-node Slurm cluster of scripts/slurm/local-cluster.sh and its test.
  slurm-wlm munge
  # The Python bindings (python/) and their example's plots.
  python3-dev pybind11-dev python3-numpy python3-matplotlib
  # scripts/step-driver.py and the step-loop test read next.yaml.
  python3-yaml
  # The fuzz preset: clang with libFuzzer (scripts/fuzz.sh).
  clang libfuzzer-14-dev
  # Compiler cache: CI rebuilds from a fresh clone (scripts/ccache-env.sh).
  ccache
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
