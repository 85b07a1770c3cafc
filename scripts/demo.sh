#!/usr/bin/env bash
# make demo: runs the main job on the bundled map and says where its outputs went.
set -euo pipefail
build="${1:-build}"
out="out/demo"
mkdir -p "$out"
"./$build/kinonav" costmap --out "$out/costmap.png"
echo "demo: costmap picture in $out/costmap.png"
