#!/usr/bin/env bash
# Builds the fuzz preset (clang + libFuzzer, ASan + UBSan) and runs each
# reader's libFuzzer target for SECONDS from its seed corpus
# tests/fuzz/corpus/<target>/ (new inputs go to build/fuzz/corpus/<target>/,
# crashes to build/fuzz/findings/<target>/). Exit 1 on the first finding.
#   scripts/fuzz.sh            # 20 s a target
#   scripts/fuzz.sh 600 fuzz_octree fuzz_raster
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
jobs=${FVP_JOBS:-2}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_camera_info fuzz_pose fuzz_pose_list fuzz_attention fuzz_ground_truth fuzz_scene
           fuzz_planner_config fuzz_tables fuzz_raster fuzz_octree fuzz_urdf
           fuzz_joint_limits)
fi

# shellcheck source=scripts/ccache-env.sh
. scripts/ccache-env.sh
# Not -Werror: clang warns where GCC (the release and asan presets, -Werror) does not.
cmake --preset fuzz -DFVP_WERROR=OFF "${launcher[@]}" > /dev/null
cmake --build --preset fuzz -j "$jobs" --target "${targets[@]}"

export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for target in "${targets[@]}"; do
  seeds=tests/fuzz/corpus/$target
  corpus=build/fuzz/corpus/$target
  findings=build/fuzz/findings/$target
  mkdir -p "$corpus" "$findings"
  echo "fuzz.sh: $target for ${seconds}s"
  # -timeout: an input taking 10 s is a hang; -rss_limit_mb: a memory blow-up.
  if ! build/fuzz/tests/fuzz/"$target" "$corpus" "$seeds" -max_total_time="$seconds" \
      -timeout=10 -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$findings/" \
      -print_final_stats=1 2> "build/fuzz/$target.log"; then
    tail -40 "build/fuzz/$target.log" >&2
    echo "fuzz.sh: $target found a crash, hang or leak: $findings" >&2
    exit 1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added" "build/fuzz/$target.log" |
    tr '\n' ' ' | sed "s/^/fuzz.sh: $target: /"
  echo
done
