#!/usr/bin/env python3
"""Soak: a seeded sweep of closed-loop runs on random worlds (issue 18, item 2).

usage: /usr/bin/python3 benchmarks/soak.py [--build build] [--out out/soak] [--runs 200] [--first-seed 1]
                                           [--jobs 1] [--size-min 10] [--size-max 14] [--report FILE]
                                           [--check] [--seeds N ...]

World seed s gives, always the same for the same s and options:
  * a map from the project's generator: `kinonav make-map --seed s` (a walled rectangle of
    random convex and non-convex polygons, free space connected), W x H metres drawn in
    [size-min, size-max], 0.05 m cells;
  * a start and a goal at least 0.9 m from every obstacle, at least half the map's diagonal apart;
  * 1-4 boxes the map does not know (`world: add:`), a third of them near the straight line from
    start to goal (so they often close the route the first plan takes), kept 1.2 m clear of the
    start and the goal, and never closing the way: the robot's circumscribed disc plus 0.1 m
    (0.46 m) must still fit from start to goal in the true world (a flood fill);
  * 1-2 blind walkers (discs of 0.25-0.35 m bouncing between two waypoints at 0.2-0.5 m/s; they do
    not avoid the robot), their tracks 2-8 m long (1.5-3 m where no longer one fits) in open space: every point of
    a track is at least radius + 0.7 m from the true world's obstacles (room for the 0.40 m wide robot to
    step aside) and radius + 1.5 m from the start and the goal (a walker does not walk over the robot
    at rest at either end); two thirds of the tracks are centred near the straight line from start
    to goal, so most walkers meet the robot.
Each world is written to OUT/worlds/soak_<s>/ (map.yaml + map.pgm + scenario.yaml) and run with
`kinonav simulate scenario.yaml --frame-period 0 --no-html` (virtual time) into
OUT/worlds/soak_<s>/run/. A run that does not arrive without collision is a failure; its folder is
copied to OUT/failures/soak_<s>/ (replay: `kinonav simulate OUT/failures/soak_<s>/scenario.yaml`).

Targets (--check exits 1 when one is missed): 0 collisions in all runs, >= 98 % arrive.
--report writes the Markdown result (benchmarks/results/soak.md for the full sweep).
Needs numpy, scipy and PyYAML (Debian: python3-numpy python3-scipy python3-yaml).
"""
import argparse
import concurrent.futures
import datetime
import json
import math
import os
import platform
import random
import shutil
import subprocess
import sys
import time

import yaml

try:
    import numpy as np
    from scipy import ndimage
except ImportError as e:  # pragma: no cover - environment check
    sys.exit(f"{e}: soak.py needs numpy and scipy (apt-get install python3-numpy python3-scipy; "
             "with a pyenv python first in PATH run it as /usr/bin/python3)")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from closed_loop import RosMap  # noqa: E402  (map reading and box/disc rasterisation, SimWorld's rule)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROBOT = os.path.join(ROOT, "robots", "jueying_mini.yaml")
RESOLUTION = 0.05
START_GOAL_CLEARANCE = 0.9   # [m] start and goal from every obstacle
PASSAGE_RADIUS = 0.46        # [m] circumscribed radius of the 0.60 x 0.40 footprint (0.36) + 0.1
BOX_CLEAR_OF_ENDS = 1.2      # [m] box surface from the start and the goal
WALKER_SIDE_ROOM = 0.7       # [m] track to the true world's obstacles, beyond the walker's radius
WALKER_CLEAR_OF_ENDS = 1.5   # [m] track to the start and the goal, beyond the walker's radius
TARGET_ARRIVED = 0.98


def clearanceField(rosMap):
    """Distance [m] from each cell centre (rows top first) to the nearest obstacle cell."""
    return ndimage.distance_transform_edt(~rosMap.obstacleMask()) * rosMap.resolution


def cellOf(rosMap, x, y):
    h, _ = rosMap.pixels.shape
    col = int(math.floor((x - rosMap.origin[0]) / rosMap.resolution))
    row = h - 1 - int(math.floor((y - rosMap.origin[1]) / rosMap.resolution))
    return row, col


def clearanceAt(field, rosMap, x, y):
    row, col = cellOf(rosMap, x, y)
    h, w = field.shape
    if not (0 <= row < h and 0 <= col < w):
        return 0.0
    return float(field[row, col])


def connected(field, rosMap, a, b, radius):
    """True when a disc of `radius` can move from a to b (cells with clearance > radius)."""
    labels, _ = ndimage.label(field > radius)
    la, lb = labels[cellOf(rosMap, *a)], labels[cellOf(rosMap, *b)]
    return la != 0 and la == lb


def randomFreePoint(rng, field, rosMap, width, height, clearance):
    for _ in range(10000):
        x, y = rng.uniform(0.0, width), rng.uniform(0.0, height)
        if clearanceAt(field, rosMap, x, y) >= clearance:
            return x, y
    raise RuntimeError("no free point found")


def pointSegmentDistance(p, a, b):
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L2))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def nearLine(rng, start, goal, spread):
    t = rng.uniform(0.25, 0.75)
    return (start[0] + t * (goal[0] - start[0]) + rng.gauss(0.0, spread),
            start[1] + t * (goal[1] - start[1]) + rng.gauss(0.0, spread))


def makeWorld(kinonav, seed, outDir, sizeMin, sizeMax):
    """Writes outDir/map.yaml (+ .pgm) and outDir/scenario.yaml for world `seed`; returns the scenario."""
    rng = random.Random(seed)
    width = round(rng.uniform(sizeMin, sizeMax), 1)
    height = round(rng.uniform(sizeMin, sizeMax), 1)
    nonconvex = round(rng.uniform(0.2, 0.8), 2)
    os.makedirs(outDir, exist_ok=True)
    mapPath = os.path.join(outDir, "map.yaml")
    cmd = [kinonav, "make-map", "--out", mapPath, "--seed", str(seed), "--width", str(width), "--height", str(height),
           "--resolution", str(RESOLUTION), "--nonconvex", str(nonconvex)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stderr}")
    known = RosMap(mapPath)
    field = clearanceField(known)
    diagonal = math.hypot(width, height)

    for _ in range(1000):
        start = randomFreePoint(rng, field, known, width, height, START_GOAL_CLEARANCE)
        goal = randomFreePoint(rng, field, known, width, height, START_GOAL_CLEARANCE)
        if math.dist(start, goal) >= 0.5 * diagonal:
            break
    else:
        raise RuntimeError(f"seed {seed}: no start/goal pair")

    truth = RosMap(mapPath)
    boxes = []
    for _ in range(rng.randint(1, 4)):
        for _ in range(200):
            sx, sy = round(rng.uniform(0.4, 1.6), 2), round(rng.uniform(0.4, 1.6), 2)
            if rng.random() < 1.0 / 3.0:
                cx, cy = nearLine(rng, start, goal, 0.5)
            else:
                cx, cy = rng.uniform(0.0, width), rng.uniform(0.0, height)
            halfDiagonal = 0.5 * math.hypot(sx, sy)
            if min(math.dist((cx, cy), start), math.dist((cx, cy), goal)) < halfDiagonal + BOX_CLEAR_OF_ENDS:
                continue
            if clearanceAt(field, known, cx, cy) < 0.3:  # in free space of the known map, not in a wall
                continue
            box = {"box": {"center": [round(cx, 2), round(cy, 2)], "size": [sx, sy],
                           "yaw": round(rng.uniform(-math.pi, math.pi), 3)}}
            trial = RosMap(mapPath)
            trial.pixels = truth.pixels.copy()
            trial.addShape(box)
            if not connected(clearanceField(trial), trial, start, goal, PASSAGE_RADIUS):
                continue
            truth = trial
            boxes.append(box)
            break
    truthField = clearanceField(truth)

    walkers = []
    for k in range(rng.randint(1, 2)):
        for attempt in range(20000):
            radius = round(rng.uniform(0.25, 0.35), 2)
            speed = round(rng.uniform(0.2, 0.5), 2)
            length = rng.uniform(2.0, 8.0) if attempt < 10000 else rng.uniform(1.5, 3.0)
            heading = rng.uniform(-math.pi, math.pi)
            if rng.random() < 2.0 / 3.0:
                mx, my = nearLine(rng, start, goal, 0.3)
            else:
                mx, my = rng.uniform(0.0, width), rng.uniform(0.0, height)
            a = (mx - 0.5 * length * math.cos(heading), my - 0.5 * length * math.sin(heading))
            b = (mx + 0.5 * length * math.cos(heading), my + 0.5 * length * math.sin(heading))
            if min(pointSegmentDistance(start, a, b), pointSegmentDistance(goal, a, b)) < radius + WALKER_CLEAR_OF_ENDS:
                continue
            samples = max(2, int(length / (0.5 * RESOLUTION)))
            if all(clearanceAt(truthField, truth, a[0] + (b[0] - a[0]) * i / samples, a[1] + (b[1] - a[1]) * i / samples)
                   >= radius + WALKER_SIDE_ROOM for i in range(samples + 1)):
                walkers.append({"name": f"walker{k + 1}", "disc": {"radius": radius},
                                "waypoints": [[round(a[0], 2), round(a[1], 2)], [round(b[0], 2), round(b[1], 2)]],
                                "speed": speed})
                break
    if not walkers:
        raise RuntimeError(f"seed {seed}: no open space for a walker track")

    scenario = {
        "map": "map.yaml",
        "robot": os.path.relpath(ROBOT, outDir),
        "start": {"x": round(start[0], 2), "y": round(start[1], 2), "yaw": round(rng.uniform(-math.pi, math.pi), 3)},
        "goal": {"x": round(goal[0], 2), "y": round(goal[1], 2), "yaw": round(rng.uniform(-math.pi, math.pi), 3)},
        "world": {"add": boxes},
        "moving_obstacles": walkers,
        "planner": {"name": "kinodynamic_astar", "time_limit": 1.0},
        "lidar": {"range_max": 10.0, "fov_deg": 360, "beams": 360, "noise_std": 0.01},
        "time_limit": 300,
        "seed": seed,
    }
    with open(os.path.join(outDir, "scenario.yaml"), "w") as f:
        f.write(f"# Soak world {seed} (benchmarks/soak.py): map from `{' '.join(['kinonav'] + cmd[1:])}`\n"
                f"# (paths in this folder); {len(boxes)} unknown box(es), {len(walkers)} blind walker(s).\n"
                f"# Replay: kinonav simulate scenario.yaml\n")
        yaml.safe_dump(scenario, f, default_flow_style=None, sort_keys=False)
    return scenario


def outcome(run):
    if run["success"]:
        return "success"
    if run["collisions"] > 0:
        return "collision"
    return "timeout" if run["timeout"] else "stopped"


def soakOne(kinonav, seed, outRoot, sizeMin, sizeMax, reuse=False):
    worldDir = os.path.join(outRoot, "worlds", f"soak_{seed}")
    runDir = os.path.join(worldDir, "run")
    scenarioPath = os.path.join(worldDir, "scenario.yaml")
    # --reuse keeps a finished run of an unchanged world (the world is a function of seed and options)
    previous = None
    if reuse and os.path.exists(os.path.join(runDir, "run.json")):
        with open(scenarioPath) as f:
            previous = f.read()
    scenario = makeWorld(kinonav, seed, worldDir, sizeMin, sizeMax)
    cmd = [kinonav, "simulate", scenarioPath, "--out", runDir, "--frame-period", "0", "--no-html"]
    wall = time.time()
    costPath = os.path.join(runDir, "soak_cost.json")
    with open(scenarioPath) as f:
        unchanged = previous is not None and f.read() == previous and os.path.exists(costPath)
    if not unchanged:
        os.makedirs(runDir, exist_ok=True)
        logPath = os.path.join(runDir, "simulate.log")
        with open(logPath, "w") as log:
            child = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            _, status, usage = os.wait4(child.pid, 0)
        code = os.waitstatus_to_exitcode(status)
        if code not in (0, 3):
            with open(logPath) as log:
                raise RuntimeError(f"{' '.join(cmd)} failed ({code}):\n{log.read()}")
        with open(costPath, "w") as f:
            json.dump({"cpu_s": usage.ru_utime + usage.ru_stime, "wall_s": time.time() - wall}, f)
    with open(costPath) as f:
        cost = json.load(f)
    with open(os.path.join(runDir, "run.json")) as f:
        run = json.load(f)
    result = {"seed": seed, "outcome": outcome(run), "arrived": bool(run["arrived"]),
              "collisions": int(run["collisions"]), "time_s": run["total_time_s"], "length_m": run["length_m"],
              "min_clearance_m": run["min_clearance_m"], "replans": run["replans"], "evasions": run["evasions"],
              "planner_failures": run["planner_failures"], "error": run.get("error", ""),
              "boxes": len(scenario["world"]["add"]), "walkers": len(scenario["moving_obstacles"]),
              "wall_s": cost["wall_s"], "cpu_s": cost["cpu_s"], "dir": worldDir}
    if result["outcome"] != "success":
        failDir = os.path.join(outRoot, "failures", f"soak_{seed}")
        shutil.rmtree(failDir, ignore_errors=True)
        shutil.copytree(worldDir, failDir)
        result["failure_dir"] = failDir
    print(f"soak {seed}: {result['outcome']} t={result['time_s']:.1f} s collisions={result['collisions']} "
          f"min clearance={result['min_clearance_m']:.3f} m ({result['boxes']} boxes, {result['walkers']} walkers, "
          f"{result['wall_s']:.0f} s wall)", file=sys.stderr, flush=True)
    return result


def walkerAt(walker, t):
    """Centre of a bouncing walker at time t (MovingObstacle::bouncing, two waypoints)."""
    (ax, ay), (bx, by) = walker["waypoints"]
    L = math.hypot(bx - ax, by - ay)
    s = math.fmod(walker["speed"] * t, 2.0 * L)
    u = (s if s <= L else 2.0 * L - s) / L
    return ax + u * (bx - ax), ay + u * (by - ay)


def closestWalkerApproach(worldDir):
    """Least distance [m] from the robot's centre to a walker's edge over the executed run (run.csv)."""
    with open(os.path.join(worldDir, "scenario.yaml")) as f:
        walkers = yaml.safe_load(f)["moving_obstacles"]
    rows = np.loadtxt(os.path.join(worldDir, "run", "run.csv"), delimiter=",", skiprows=1, ndmin=2)
    best = math.inf
    for w in walkers:
        centres = np.array([walkerAt(w, t) for t in rows[:, 0]])
        d = np.hypot(rows[:, 1] - centres[:, 0], rows[:, 2] - centres[:, 1]) - w["disc"]["radius"]
        best = min(best, float(d.min()))
    return best


def diagnose(worldDir):
    """What the run's own records say about its first collision (or why it did not arrive)."""
    with open(os.path.join(worldDir, "run", "run.json")) as f:
        run = json.load(f)
    if not run["collision_events"]:
        return run.get("error") or outcome(run)
    with open(os.path.join(worldDir, "scenario.yaml")) as f:
        walkers = yaml.safe_load(f)["moving_obstacles"]
    hit = run["collision_events"][0]
    t = hit["t"]
    gaps = {w["name"]: math.hypot(hit["x"] - walkerAt(w, t)[0], hit["y"] - walkerAt(w, t)[1]) - w["disc"]["radius"]
            for w in walkers}
    name = min(gaps, key=gaps.get) if gaps else None
    rows = np.loadtxt(os.path.join(worldDir, "run", "run.csv"), delimiter=",", skiprows=1, ndmin=2)
    before = rows[(rows[:, 0] >= t - 2.0) & (rows[:, 0] <= t)]
    speed = float(np.hypot(before[:, 4], before[:, 5]).max()) if len(before) else math.nan
    events = run.get("events", [])
    blocked = sum(1 for e in events if e["kind"] == "blocked" and t - 3.0 <= e["t"] <= t)
    tried = [e["t"] for e in events if "evasion" in e["detail"] and e["t"] <= t + 0.3]
    if name is not None and gaps[name] < 0.45:
        what = f"{name} walked into the robot (robot at most {speed:.2f} m/s over the 2 s before)"
    else:
        what = f"the footprint touched a static obstacle (robot at most {speed:.2f} m/s over the 2 s before)"
    evasion = (f"first evasion attempt at t = {tried[0]:.1f} s" if tried else "no evasion attempted before")
    return (f"t = {t:.1f} s: {what}; {blocked} blocked plans in the 3 s before, {evasion}; "
            f"{run['collisions']} collision(s) in the run")


ENCOUNTER_DISTANCE = 1.0  # [m] robot centre to a walker's edge: the walker passed within ~0.6 m of the footprint


def summary(results):
    n = len(results)
    arrived = sum(1 for r in results if r["outcome"] == "success")
    collisions = sum(r["collisions"] for r in results)
    return {"runs": n, "arrived": arrived, "collisions": collisions, "arrived_share": arrived / n if n else 0.0,
            "ok": collisions == 0 and n > 0 and arrived / n >= TARGET_ARRIVED}


def report(results, args, elapsed, path):
    s = summary(results)
    commit = subprocess.run(["git", "-C", ROOT, "log", "-1", "--format=%h", "--", "src", "include"],
                            capture_output=True, text=True).stdout.strip()
    times = sorted(r["time_s"] for r in results if r["outcome"] == "success")
    clear = sorted(r["min_clearance_m"] for r in results)
    lines = [
        "# Soak: closed-loop runs on random worlds (issue 18, item 2)",
        "",
        "Command (from the repository root, build in `build/`):",
        "",
        f"    nice -n 5 /usr/bin/python3 benchmarks/soak.py --build {args.build} --runs {args.runs} "
        f"--first-seed {args.first_seed} --jobs {args.jobs} --report benchmarks/results/soak.md \\\n"
        "        --keep-failures benchmarks/soak_failures",
        "",
        "(CTest: `ctest -R soak_sweep` in the build folder, label `long`; `soak_quick` runs 3 small worlds in `make test`.)",
        "",
        f"Code: `kinonav` built from the sources of commit `{commit}` (the last change to src/ or include/). "
        f"Machine: {platform.node()}, {os.cpu_count()} cores, shared (the runs are in virtual time). "
        f"Cost: {sum(r['cpu_s'] for r in results) / 3600:.2f} CPU hours of `kinonav simulate` in all "
        f"(median {sorted(r['cpu_s'] for r in results)[len(results) // 2]:.1f} CPU s a run).",
        "",
        "Set-up (benchmarks/soak.py's docstring has the details): world seeds "
        f"{args.first_seed}..{args.first_seed + args.runs - 1}; each a `kinonav make-map` world of "
        f"{args.size_min:g}-{args.size_max:g} m a side (0.05 m cells), start and goal >= 0.9 m from obstacles and at "
        "least half a diagonal apart, 1-4 boxes the map does not know (never closing the way for the "
        "robot's circumscribed disc + 0.1 m), 1-2 blind walkers (0.25-0.35 m discs, 0.2-0.5 m/s, "
        "bouncing on 2-8 m tracks in open space, clear of start and goal); robot robots/jueying_mini.yaml, "
        "Kinodynamic A* (1 s) + TEB, 360-beam lidar of 10 m, time limit 300 s, virtual time.",
        "",
        "## Result",
        "",
        f"- runs: **{s['runs']}**; arrived without collision: **{s['arrived']}** "
        f"({100.0 * s['arrived_share']:.1f} %, target >= {100 * TARGET_ARRIVED:.0f} %: "
        f"{'met' if s['arrived_share'] >= TARGET_ARRIVED else 'NOT met'})",
        f"- collisions in all runs: **{s['collisions']}** (target 0: {'met' if s['collisions'] == 0 else 'NOT met'})",
        f"- outcomes: " + ", ".join(f"{k} {sum(1 for r in results if r['outcome'] == k)}"
                                     for k in ("success", "collision", "timeout", "stopped")),
        f"- boxes {sum(r['boxes'] for r in results)}, walkers {sum(r['walkers'] for r in results)}, "
        f"evasions {sum(r['evasions'] for r in results)}, replans {sum(r['replans'] for r in results)}",
    ]
    if times:
        lines.append(f"- time to the goal: median {times[len(times) // 2]:.1f} s, worst {times[-1]:.1f} s")
    if clear:
        lines.append(f"- least footprint clearance to the true world (walkers included): worst run "
                     f"{clear[0]:.3f} m, median {clear[len(clear) // 2]:.3f} m")
    approach = sorted(closestWalkerApproach(r["dir"]) for r in results)
    lines.append(f"- walker encounters (a walker's edge within {ENCOUNTER_DISTANCE:g} m of the robot's centre, i.e. "
                 f"about {ENCOUNTER_DISTANCE - 0.36:.1f} m of the footprint): "
                 f"**{sum(1 for a in approach if a < ENCOUNTER_DISTANCE)}** runs; closest approach of a walker's edge "
                 f"to the robot's centre: {approach[0]:.2f} m (median over runs {approach[len(approach) // 2]:.2f} m)")
    failures = [r for r in results if r["outcome"] != "success"]
    lines += ["", "## Failures", ""]
    if not failures:
        lines.append("None.")
    else:
        lines += ["Each failed world is kept in `benchmarks/soak_failures/seed_<seed>/` (scenario.yaml and its map, `--keep-failures`; "
                  "the whole run is in `out/soak/failures/soak_<seed>/`); "
                  "replay with `kinonav simulate benchmarks/soak_failures/seed_<seed>/scenario.yaml`, or regenerate it with "
                  "`benchmarks/soak.py --seeds <seed>`.", "",
                  "| seed | outcome | time [s] | collisions | min clear. [m] | replans | evasions | planner failures | first collision (from run.json and run.csv) |",
                  "|---:|---|---:|---:|---:|---:|---:|---:|---|"]
        for r in failures:
            lines.append(f"| {r['seed']} | {r['outcome']} | {r['time_s']:.1f} | {r['collisions']} | "
                         f"{r['min_clearance_m']:.3f} | {r['replans']} | {r['evasions']} | {r['planner_failures']} | "
                         f"{diagnose(r['dir'])} |")
    lines += ["", WALKERS]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


# How the navigator keeps clear of the blind walkers (what the failures of earlier sweeps taught).
WALKERS = """## How the robot keeps clear of blind walkers

The navigator evades as soon as `EvasionPlanner::threatened()` holds and the way it follows is
blocked (the remaining plan collides in the costmap, or the band meets a walker's predicted disc;
`Navigator::evadeEarly`), not only when a plan fails: replans into a walker's lane keep succeeding
and keep being blocked again (soak world 39, the scenario test
`ScenarioRunner.RobotStepsAsideWhileReplansKeepBeingBlockedByAWalker`, scenarios/soak_walker_crossing/).

A walker turns back at the end of its track, which a constant-velocity prediction cannot foresee
(its velocity estimate lags each turn by about a second). The costmap updater therefore keeps each
walker's trail, the disc centres the lidar saw over the last 20 s, with the highest speed seen
along it (`PredictedObstacle::trail`, `trail_speed`). The evasion's pose keeps clear of the whole
trail, its manoeuvre of the trail's points the walker can reach from where it is at that speed by
each sample's time, and `threatened()` and the early evasion's band check count the trail too
(`EvasionParams::trails`); only the check for resuming after an evasion uses the velocity alone, so
the robot crosses behind a walker walking away. Worlds 22, 58 and 111, where the robot met a
walker turning back at its track's end, arrive without collision (`kinonav simulate` on each);
world 22 is the scenario test
`ScenarioRunner.RobotKeepsOutOfTheLaneOfAWalkerThatMayTurnBack` (scenarios/soak_walker_turning/).

![soak world 22: the robot steps out of the lane (brown) of the walker (orange) as it nears the track's end, waits there, and crosses behind it once it walks away](soak_seed22_evasion.png)"""


def keepFailures(results, keepDir):
    """Copies each failed world (scenario.yaml, map.yaml, map.pgm; not the run) to keepDir/seed_<s>/,
    the robot path rewritten for its new place, so it can be replayed from the repository."""
    for r in results:
        if r["outcome"] == "success":
            continue
        dst = os.path.join(keepDir, f"seed_{r['seed']}")
        os.makedirs(dst, exist_ok=True)
        for name in ("map.yaml", "map.pgm"):
            shutil.copy(os.path.join(r["dir"], name), dst)
        with open(os.path.join(r["dir"], "scenario.yaml")) as f:
            scenario = yaml.safe_load(f)
        scenario["robot"] = os.path.relpath(ROBOT, dst)
        with open(os.path.join(dst, "scenario.yaml"), "w") as f:
            f.write(f"# Soak world {r['seed']} (benchmarks/soak.py --seeds {r['seed']}), kept because the run failed:\n"
                    f"# {diagnose(r['dir'])}\n"
                    f"# Replay from the repository root: kinonav simulate {os.path.relpath(dst, ROOT)}/scenario.yaml\n")
            yaml.safe_dump(scenario, f, default_flow_style=None, sort_keys=False)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="out/soak")
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--seeds", type=int, nargs="+", help="run these world seeds instead of --first-seed/--runs")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--size-min", type=float, default=10.0)
    ap.add_argument("--size-max", type=float, default=14.0)
    ap.add_argument("--report", help="write the Markdown result here")
    ap.add_argument("--check", action="store_true", help="exit 1 unless 0 collisions and >= 98 %% arrive")
    ap.add_argument("--keep-failures", help="copy each failed world (scenario and map) into this folder")
    ap.add_argument("--reuse", action="store_true", help="keep the finished runs of unchanged worlds in OUT")
    ap.add_argument("--from-json", help="write --report from a finished sweep's OUT/soak.json instead of running")
    args = ap.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            results = json.load(f)
        if args.report:
            report(results, args, float("nan"), args.report)
        if args.keep_failures:
            keepFailures(results, args.keep_failures)
        return
    kinonav = os.path.abspath(os.path.join(args.build, "kinonav"))
    if not os.access(kinonav, os.X_OK):
        sys.exit(f"{kinonav}: no kinonav executable (build it: cmake --build {args.build} --target kinonav_cli)")
    if args.runs < 1 or args.jobs < 1 or not (0 < args.size_min <= args.size_max):
        sys.exit("--runs and --jobs must be >= 1 and 0 < --size-min <= --size-max")
    seeds = args.seeds or list(range(args.first_seed, args.first_seed + args.runs))
    out = os.path.abspath(args.out)
    began = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda s: soakOne(kinonav, s, out, args.size_min, args.size_max, args.reuse), seeds))
    elapsed = time.time() - began
    with open(os.path.join(out, "soak.json"), "w") as f:
        json.dump(results, f, indent=1)
    s = summary(results)
    print(f"soak: {s['arrived']} of {s['runs']} arrived without collision ({100 * s['arrived_share']:.1f} %), "
          f"{s['collisions']} collisions; {elapsed:.0f} s wall", flush=True)
    for r in results:
        if r["outcome"] != "success":
            print(f"  failure: seed {r['seed']} {r['outcome']}: replay with "
                  f"{kinonav} simulate {r['failure_dir']}/scenario.yaml", flush=True)
    if args.report:
        report(results, args, elapsed, args.report)
    if args.keep_failures:
        keepFailures(results, args.keep_failures)
    if args.check and not s["ok"]:
        sys.exit(1)


if __name__ == "__main__":
    main()
