#!/usr/bin/env bash
# The closed loop through the driver bridge and a faulty link, as three programs:
#   kinonav simulate --bridge -> kinonav-faultylink -> kinonav-simrobot (all on 127.0.0.1).
# Usage: scripts/bridge-faults.sh OUT_DIR RESTART_AFTER_S [kinonav-faultylink options...]
#   RESTART_AFTER_S > 0 stops kinonav-simrobot (SIGINT) that many seconds after the start and
#   starts a new one 1 s later (it boots in manual mode, its odometry at its origin again).
# Environment: BUILD (default build), SCENARIO (default scenarios/unknown_obstacle.yaml),
#   PORT_BASE (default 47890: ports +3 robot, +5 link bridge side, +7 bridge, +8 link robot side).
# Prints the run's summary, the link's counters and the robot's; exits with kinonav simulate's code.
set -uo pipefail
out="$1"; restart="$2"; shift 2
build="${BUILD:-build}"; scenario="${SCENARIO:-scenarios/unknown_obstacle.yaml}"; base="${PORT_BASE:-47890}"
robot="127.0.0.1:$((base + 3))"; linkBridge="127.0.0.1:$((base + 5))"
bridgeLocal="127.0.0.1:$((base + 7))"; linkRobot="127.0.0.1:$((base + 8))"
robotFile="$(sed -n 's/^robot: *//p' "$scenario")"
robotFile="$(dirname "$scenario")/$robotFile"
mkdir -p "$out"
"./$build/kinonav-simrobot" --listen "$robot" --state-to "$linkRobot" --robot "$robotFile" \
  --log "$out/robot1.csv" > "$out/simrobot1.txt" 2>&1 &
sr=$!
"./$build/kinonav-faultylink" --listen "$linkBridge" --robot "$robot" --state-listen "$linkRobot" "$@" \
  > "$out/link.txt" 2>&1 &
fl=$!
sleep 0.3
"./$build/kinonav" simulate "$scenario" --bridge "$linkBridge" --bridge-local "$bridgeLocal" --out "$out/sim" \
  > "$out/simulate.txt" 2>&1 &
sim=$!
if [ "$restart" != 0 ]; then
  sleep "$restart"; kill -INT "$sr"; wait "$sr"; sleep 1
  "./$build/kinonav-simrobot" --listen "$robot" --state-to "$linkRobot" --robot "$robotFile" \
    --log "$out/robot2.csv" > "$out/simrobot2.txt" 2>&1 &
  sr=$!
fi
wait "$sim"; rc=$?
kill -INT "$sr" "$fl"; wait "$sr" "$fl"
grep -E '^(result|collisions)' "$out/simulate.txt"
grep -v 'bridge side' "$out/link.txt"
cat "$out"/simrobot*.txt | grep -v listening
exit "$rc"
