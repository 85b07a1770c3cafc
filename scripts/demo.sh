#!/usr/bin/env bash
# make demo: plans across the bundled map with Kinodynamic A* (the paper's front end) and says
# where its outputs went.
set -euo pipefail
build="${1:-build}"
out="out/demo"
mkdir -p "$out"
"./$build/kinonav" costmap --out "$out/costmap.png"
"./$build/kinonav" plan --out "$out/plan"
echo "demo: costmap picture in $out/costmap.png"
echo "demo: plan in $out/plan/ (trajectory.csv, plan.json, plan.png, plan.svg)"
