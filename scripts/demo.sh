#!/usr/bin/env bash
# make demo: plans across the bundled map with Kinodynamic A* (the paper's front end), then runs
# the bundled closed-loop scenario (replanning, local TEB, lidar, simulated quadruped), and says
# where the outputs went.
set -euo pipefail
build="${1:-build}"
out="out/demo"
mkdir -p "$out"
"./$build/kinonav" costmap --out "$out/costmap.png"
"./$build/kinonav" plan --out "$out/plan"
echo "demo: costmap picture in $out/costmap.png"
# The closed loop ends the demo; a run that does not reach its goal exits 3 and fails the demo.
"./$build/kinonav" simulate scenarios/default.yaml --out "$out/simulate"
echo "demo: plan in $out/plan/ (trajectory.csv, plan.json, plan.png, plan.svg, view.html)"
echo "demo: closed-loop run in $out/simulate/ (run.json, run.csv, run.png, run.svg, run.gif, run_animation.svg, frames/)"
echo "demo: open the run in a browser (no server needed): $(realpath "$out/simulate/view.html")"
echo "demo: the plan's viewer: $(realpath "$out/plan/view.html")"
