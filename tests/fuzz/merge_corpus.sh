#!/bin/bash
# Merges what the fuzz runs found (BUILD/fuzz/corpus-<name>/, grown by the '<target>' and
# '<target>_million' CTests) into the committed seeds (tests/fuzz/corpus/<name>/) with libFuzzer's
# -merge=1: an input is added only when it reaches coverage the committed corpus does not, so the
# named seeds and regression inputs stay and the corpus stays small.
# usage: tests/fuzz/merge_corpus.sh [BUILD_DIR] [TARGET ...]   (default build/, every target)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
shift || true
declare -A corpus=([fuzz_packet_parser]=packets [fuzz_pgm_reader]=pgm [fuzz_png_reader]=png [fuzz_ros_map]=ros_map
                   [fuzz_movingai_map]=movingai [fuzz_robot_yaml]=robot [fuzz_trajectory_csv]=trajectory
                   [fuzz_scenario]=scenario)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_packet_parser fuzz_pgm_reader fuzz_png_reader fuzz_ros_map fuzz_movingai_map
                                     fuzz_robot_yaml fuzz_trajectory_csv fuzz_scenario)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  c=${corpus[$t]:?unknown fuzz target $t}
  found="$build/fuzz/corpus-$c"
  [ -d "$found" ] || { echo "$t: no $found (run the fuzz tests first)"; continue; }
  before=$(ls "$root/tests/fuzz/corpus/$c" | wc -l)
  "$build/$t" -merge=1 -rss_limit_mb=1536 -timeout=10 -max_len=65536 "$root/tests/fuzz/corpus/$c" "$found" 2>/dev/null
  echo "$t: tests/fuzz/corpus/$c $before -> $(ls "$root/tests/fuzz/corpus/$c" | wc -l) files," \
       "$(du -sk "$root/tests/fuzz/corpus/$c" | cut -f1) KiB"
done
