#!/usr/bin/env python3
"""Closed-loop benchmark on real maps: runs `kinonav simulate` for every scenario of
benchmarks/closed_loop.yaml and writes a Markdown table (executed time against the physical bound
and against the first global plan, collisions, clearance) and one picture of the speed along the
route per scenario.

usage: python3 benchmarks/closed_loop.py [--build build] [--out out/closed_loop] [--spec FILE]
                                         [--results DIR] [--only NAME ...] [--jobs N] [--reuse]
                                         [--planner-param KEY=VALUE ...]

--planner-param is handed to every `kinonav simulate` run (e.g. model=isotropic: the paper's
front end instead of the scenarios' own planner parameters); the Makefile's
`make bench-closed-loop PLANNER_PARAMS="model=isotropic"` does the same.

The bound of a scenario is L / v_max + v_max / a_max: L is the shortest route for the robot's
inscribed circle on the known map plus the boxes the map does not know (the scenario's
`world: add:`), v_max = max_vel_x, a_max = acc_lim_x of the robot file (the time to cover L at
v_max, plus what starting and stopping at a_max costs at least). L is found in two steps:
  1. `kinonav plan --planner grid_astar` (the project's 8-connected grid A*, on the costmap cells
     whose centre is farther than the inscribed radius from every obstacle cell, unknown = obstacle)
     on a copy of the map, written into the output folder, in which the cells whose centre lies in
     an added box or disc are occupied (SimWorld's rule);
  2. that cell path pulled taut (a vertex is dropped when the straight segment between its
     neighbours crosses only cells that grid A* may use, sampled every quarter cell), because an
     8-connected path is up to 8.2 % longer than the straight route it stands for.
Both lengths are reported (L_grid, L). The moving obstacles are not part of L.

Writes RESULTS/closed_loop.md and RESULTS/closed_loop_<scenario>.png (default RESULTS =
benchmarks/results); the runs themselves go to OUT/<scenario>/ (run.json, run.csv, run.png) and
OUT/<scenario>/bound/ (the map with the boxes and the grid A* plan).
Needs numpy and matplotlib (Debian: python3-numpy, python3-matplotlib; scripts/install-deps.sh).
"""
import argparse
import concurrent.futures
import json
import math
import os
import platform
import re
import statistics
import subprocess
import sys

import yaml

import closed_loop_breakdown

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # pragma: no cover - environment check
    sys.exit(f"{e}: closed_loop.py needs numpy and matplotlib (apt-get install python3-numpy python3-matplotlib; "
             "with a pyenv python first in PATH run it as /usr/bin/python3)")

TARGETS = {"bound_median": 1.30, "bound_worst": 1.6, "planned_median": 1.15}


# ---------------------------------------------------------------------------------------------
# Maps: ROS map_server YAML + PGM (P5, 8 bit), read as the project's RosMapLoader does (trinary).

def readPgm(path):
    with open(path, "rb") as f:
        data = f.read()
    tokens = []
    pos = 0
    while len(tokens) < 4:
        m = re.compile(rb"\s*(#[^\n]*\n\s*)*([^\s#]+)").match(data, pos)
        if not m:
            raise ValueError(f"{path}: bad PGM header")
        tokens.append(m.group(2))
        pos = m.end()
    if tokens[0] != b"P5":
        raise ValueError(f"{path}: only binary PGM (P5) is supported, got {tokens[0]!r}")
    width, height, maxval = int(tokens[1]), int(tokens[2]), int(tokens[3])
    if maxval > 255:
        raise ValueError(f"{path}: 16-bit PGM not supported")
    pos += 1  # the single whitespace after maxval
    pixels = np.frombuffer(data, dtype=np.uint8, count=width * height, offset=pos).reshape(height, width)
    return pixels.copy(), maxval


def writePgm(path, pixels, maxval):
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n%d\n" % (pixels.shape[1], pixels.shape[0], maxval))
        f.write(np.ascontiguousarray(pixels, dtype=np.uint8).tobytes())


class RosMap:
    def __init__(self, yamlPath):
        with open(yamlPath) as f:
            self.meta = yaml.safe_load(f)
        self.dir = os.path.dirname(os.path.abspath(yamlPath))
        mode = self.meta.get("mode", "trinary")
        if mode != "trinary":
            raise ValueError(f"{yamlPath}: mode {mode!r}: closed_loop.py reads trinary maps only")
        self.pixels, self.maxval = readPgm(os.path.join(self.dir, self.meta["image"]))
        self.resolution = float(self.meta["resolution"])
        self.origin = [float(v) for v in self.meta["origin"][:2]]
        self.negate = int(self.meta["negate"])

    def occupiedValue(self):
        return self.maxval if self.negate else 0

    def centres(self):
        """World x (columns) and y (rows of the image, top row first) of the cell centres."""
        h, w = self.pixels.shape
        xs = self.origin[0] + (np.arange(w) + 0.5) * self.resolution
        ys = self.origin[1] + (h - 1 - np.arange(h) + 0.5) * self.resolution
        return xs, ys

    def addShape(self, shape):
        """Cells whose centre lies in the shape become occupied (SimWorld::addObstacle)."""
        xs, ys = self.centres()
        X, Y = np.meshgrid(xs, ys)
        if "box" in shape:
            b = shape["box"]
            cx, cy = b["center"]
            sx, sy = b["size"]
            yaw = float(b.get("yaw", 0.0))
            c, s = math.cos(yaw), math.sin(yaw)
            lx = c * (X - cx) + s * (Y - cy)
            ly = -s * (X - cx) + c * (Y - cy)
            inside = (np.abs(lx) <= 0.5 * sx) & (np.abs(ly) <= 0.5 * sy)
        elif "disc" in shape:
            d = shape["disc"]
            cx, cy = d["center"]
            inside = (X - cx) ** 2 + (Y - cy) ** 2 <= float(d["radius"]) ** 2
        else:
            raise ValueError(f"world.add: closed_loop.py knows box and disc shapes, got {sorted(shape)}")
        self.pixels[inside] = self.occupiedValue()

    def obstacleMask(self):
        """Occupied or unknown cells (rows top first), as the planning costmap sees them."""
        shade = self.pixels.astype(np.float64) / self.maxval
        p = shade if self.negate else 1.0 - shade
        free = p < float(self.meta["free_thresh"])
        return ~free  # occupied and unknown are both obstacles for planning

    def write(self, yamlPath):
        image = os.path.splitext(os.path.basename(yamlPath))[0] + ".pgm"
        writePgm(os.path.join(os.path.dirname(yamlPath), image), self.pixels, self.maxval)
        meta = dict(self.meta)
        meta["image"] = image
        with open(yamlPath, "w") as f:
            yaml.safe_dump(meta, f)


def usableCells(obstacles, resolution, radius):
    """Cells grid A* may use: no obstacle cell centre (nor the ring outside the map) within
    `radius` of the cell centre (the costmap's 'inscribed' test, distance <= l1)."""
    h, w = obstacles.shape
    r = int(math.floor(radius / resolution))
    padded = np.ones((h + 2 * r + 2, w + 2 * r + 2), dtype=bool)
    padded[r + 1:r + 1 + h, r + 1:r + 1 + w] = obstacles
    near = np.zeros((h, w), dtype=bool)
    for dy in range(-r - 1, r + 2):
        for dx in range(-r - 1, r + 2):
            if (dx * dx + dy * dy) * resolution * resolution <= radius * radius + 1e-12:
                near |= padded[r + 1 + dy:r + 1 + dy + h, r + 1 + dx:r + 1 + dx + w]
    return ~near


def pullTaut(points, usable, rosMap):
    """Greedy string pulling of a polyline over the usable cells: from each kept vertex, go on to
    later vertices while the straight segment to them stays visible (every quarter-cell sample on
    a usable cell); the last visible one is kept next. Repeated on the result resampled every cell
    until it stops getting shorter (one pass depends on where the grid path's vertices lie);
    tests/support/ShortestRoute.h is the same for the C++ tests."""
    h, w = usable.shape
    res = rosMap.resolution

    def cellOf(x, y):
        i = int(math.floor((x - rosMap.origin[0]) / res))
        j = int(math.floor((y - rosMap.origin[1]) / res))
        return i, h - 1 - j

    def visible(a, b):
        n = max(1, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / (0.25 * res))))
        for k in range(n + 1):
            t = k / n
            i, row = cellOf(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
            if not (0 <= i < w and 0 <= row < h) or not usable[row, i]:
                return False
        return True

    def pull(pts):
        out = [pts[0]]
        k = 0
        while k < len(pts) - 1:
            far = k + 1
            while far + 1 < len(pts) and visible(pts[k], pts[far + 1]):
                far += 1
            out.append(pts[far])
            k = far
        return out

    def resample(pts):
        dense = [pts[0]]
        for a, b in zip(pts, pts[1:]):
            n = max(1, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / res)))
            dense += [(a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n) for i in range(1, n + 1)]
        return dense

    taut = pull(points)
    for _ in range(20):
        better = pull(resample(taut))
        if polylineLength(better) > polylineLength(taut) - 1e-6:
            break
        taut = better
    return taut


def polylineLength(points):
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:]))


def shortestRoute(kinonav, scenario, scenarioPath, robot, outDir):
    """(L_grid, L, polyline) for the scenario's start and goal on its known map plus boxes."""
    os.makedirs(outDir, exist_ok=True)
    here = os.path.dirname(os.path.abspath(scenarioPath))
    rosMap = RosMap(os.path.join(here, scenario["map"]))
    for shape in (scenario.get("world") or {}).get("add", []) or []:
        rosMap.addShape(shape)
    mapPath = os.path.join(outDir, "map_with_boxes.yaml")
    rosMap.write(mapPath)
    s, g = scenario["start"], scenario["goal"]
    robotPath = os.path.join(here, scenario["robot"])
    cmd = [kinonav, "plan", "--map", mapPath, "--robot", robotPath, "--planner", "grid_astar",
           "--start", f"{s['x']},{s['y']},{s.get('yaw', 0.0)}", "--goal", f"{g['x']},{g['y']},{g.get('yaw', 0.0)}",
           "--time-limit", "30", "--out", outDir, "--json"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}): no route for the bound\n{done.stderr}")
    plan = json.loads(done.stdout)
    points = []
    with open(os.path.join(outDir, "trajectory.csv")) as f:
        header = f.readline().strip().split(",")
        ix, iy = header.index("x"), header.index("y")
        for line in f:
            v = line.split(",")
            p = (float(v[ix]), float(v[iy]))
            if not points or math.hypot(p[0] - points[-1][0], p[1] - points[-1][1]) > 1e-9:
                points.append(p)
    inscribed = inscribedRadius(robot)
    usable = usableCells(rosMap.obstacleMask(), rosMap.resolution, inscribed)
    taut = pullTaut(points, usable, rosMap)
    return plan["length_m"], polylineLength(taut), taut, rosMap


def inscribedRadius(robot):
    """Distance from the centre to the nearest edge of the footprint polygon."""
    fp = robot["footprint"]
    best = math.inf
    for a, b in zip(fp, fp[1:] + fp[:1]):
        ex, ey = b[0] - a[0], b[1] - a[1]
        n = math.hypot(ex, ey)
        best = min(best, abs(ex * a[1] - ey * a[0]) / n)
    return best


# ---------------------------------------------------------------------------------------------

def readRunCsv(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        for line in f:
            rows.append([float(v) for v in line.split(",")])
    a = np.array(rows)
    return {name: a[:, k] for k, name in enumerate(header)}


def runOne(kinonav, root, entry, outRoot, framePeriod, reuse=False, plannerParams=()):
    name = entry["name"]
    scenarioPath = os.path.join(root, entry["scenario"])
    with open(scenarioPath) as f:
        scenario = yaml.safe_load(f)
    with open(os.path.join(os.path.dirname(scenarioPath), scenario["robot"])) as f:
        robot = yaml.safe_load(f)
    out = os.path.join(outRoot, name)
    print(f"running {name} ({entry['scenario']})", file=sys.stderr, flush=True)
    lGrid, lTaut, taut, rosMap = shortestRoute(kinonav, scenario, scenarioPath, robot, os.path.join(out, "bound"))
    cmd = [kinonav, "simulate", scenarioPath, "--out", out, "--frame-period", str(framePeriod)]
    for kv in plannerParams:
        cmd += ["--planner-param", kv]
    if not (reuse and os.path.exists(os.path.join(out, "run.json"))):
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode not in (0, 3):
            raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stderr}")
    with open(os.path.join(out, "run.json")) as f:
        run = json.load(f)
    return {"entry": entry, "scenario": scenario, "robot": robot, "run": run, "dir": out,
            "L_grid": lGrid, "L": lTaut, "taut": taut, "map": rosMap, "command": " ".join(cmd)}


def measure(r):
    run, robot = r["run"], r["robot"]
    vmax, amax = float(robot["max_vel_x"]), float(robot["acc_lim_x"])
    bound = r["L"] / vmax + vmax / amax
    plans = run.get("plans")
    if plans is None:
        raise RuntimeError(f"{r['dir']}/run.json has no 'plans' (a kinonav older than this script)")
    planned = plans[0]["duration_s"] if plans else math.nan
    t = run["total_time_s"]
    csv = readRunCsv(os.path.join(r["dir"], "run.csv"))
    speed = np.hypot(csv["vx"], csv["vy"])
    dt = np.diff(csv["t"], append=csv["t"][-1])
    return {"bound": bound, "planned": planned, "time": t, "ratio_bound": t / bound, "ratio_planned": t / planned,
            "standing_s": float(dt[speed < 0.05].sum()), "slow_s": float(dt[speed < 0.3].sum()), "fast_s": float(dt[speed >= 0.7].sum()),
            "mean_speed": run["length_m"] / t if t > 0 else math.nan, "csv": csv, "speed": speed,
            "first_plan_length": plans[0]["length_m"] if plans else math.nan}


def picture(r, m, path):
    csv, speed, robot = m["csv"], m["speed"], r["robot"]
    vmax = float(robot["max_vel_x"])
    rm = r["map"]
    xs, ys = csv["x"], csv["y"]
    taut = np.array(r["taut"])
    pad = 2.0
    x0, x1 = min(xs.min(), taut[:, 0].min()) - pad, max(xs.max(), taut[:, 0].max()) + pad
    y0, y1 = min(ys.min(), taut[:, 1].min()) - pad, max(ys.max(), taut[:, 1].max()) + pad
    mapHeight = min(6.0, max(2.0, 11.0 * (y1 - y0) / (x1 - x0)))
    fig, (axMap, axDist, axTime) = plt.subplots(
        3, 1, figsize=(11, mapHeight + 5.5), gridspec_kw={"height_ratios": [mapHeight, 2.5, 2.5]})
    # Top: the route over the known map with the boxes, coloured by speed; the taut route (L) dashed.
    h, w = rm.pixels.shape
    extent = [rm.origin[0], rm.origin[0] + w * rm.resolution, rm.origin[1], rm.origin[1] + h * rm.resolution]
    axMap.imshow(np.where(rm.obstacleMask(), 0.25, 1.0), cmap="gray", vmin=0, vmax=1, extent=extent,
                 interpolation="nearest")
    for k, mo in enumerate(r["scenario"].get("moving_obstacles", []) or []):
        wp = np.array(mo["waypoints"])
        axMap.plot(wp[:, 0], wp[:, 1], color="tab:red", lw=2, ls=":", label="walker track" if k == 0 else None)
    axMap.plot(taut[:, 0], taut[:, 1], "k--", lw=1.0, label=f"shortest route L = {r['L']:.1f} m")
    sc = axMap.scatter(xs, ys, c=speed, cmap="viridis", vmin=0, vmax=vmax, s=3)
    axMap.plot(xs[0], ys[0], "go", ms=6)
    axMap.plot(r["scenario"]["goal"]["x"], r["scenario"]["goal"]["y"], "r*", ms=10)
    axMap.set_xlim(x0, x1)
    axMap.set_ylim(y0, y1)
    axMap.set_aspect("equal")
    axMap.set_xlabel("x [m]")
    axMap.set_ylabel("y [m]")
    axMap.legend(loc="best", fontsize=7)
    fig.colorbar(sc, ax=axMap, label="speed [m/s]", shrink=0.9)
    run = r["run"]
    fig.suptitle(f"{r['entry']['name']}: {m['time']:.1f} s executed, bound {m['bound']:.1f} s "
                    f"({m['ratio_bound']:.2f}x), first plan {m['planned']:.1f} s ({m['ratio_planned']:.2f}x), "
                    f"{run['collisions']} collisions", fontsize=10)
    # Middle: speed against the distance walked; bottom: against time (standing still shows here).
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(xs), np.diff(ys)))])
    replanTimes = [p["t"] for p in run.get("plans", [])[1:]]
    for ax, x, label in ((axDist, s, "distance along the executed route [m]"), (axTime, csv["t"], "time [s]")):
        ax.plot(x, speed, color="tab:blue", lw=1.0, label="executed speed |v|")
        ax.axhline(vmax, color="tab:red", ls="--", lw=1, label=f"max_vel_x = {vmax:g} m/s")
        for t in replanTimes:
            k = min(int(np.searchsorted(csv["t"], t)), len(x) - 1)
            ax.axvline(x[k], color="0.65", lw=0.6)
        ax.set_xlabel(label + "  (grey lines: replans)")
        ax.set_ylabel("speed [m/s]")
        ax.set_ylim(0, vmax * 1.2)
        ax.set_xlim(0, max(x[-1], 1e-3))
    axTime.axvline(m["bound"], color="k", ls="--", lw=1, label=f"bound {m['bound']:.1f} s")
    axTime.axvline(m["planned"], color="tab:orange", ls="-.", lw=1, label=f"first plan {m['planned']:.1f} s")
    axTime.set_xlim(0, max(csv["t"][-1], m["bound"], m["planned"]) * 1.02)
    axDist.legend(loc="lower center", fontsize=8, ncol=2)
    axTime.legend(loc="lower center", fontsize=8, ncol=4)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def outcome(run):
    if run["success"]:
        return "success"
    return "collision" if run["arrived"] else "timeout" if run["timeout"] else "stopped"


def report(results, measures, breakdowns, spec, args, commit):
    lines = ["# Closed loop on real maps (issue 13 benchmark)", ""]
    lines.append("Command (from the repository root, build in `build/`):")
    lines.append("")
    extra = "".join(f" --planner-param {kv}" for kv in args.planner_param)
    makeVar = f' PLANNER_PARAMS="{" ".join(args.planner_param)}"' if args.planner_param else ""
    lines.append(f"    make bench-closed-loop{makeVar}        # = /usr/bin/python3 benchmarks/closed_loop.py --build build{extra}")
    lines.append("")
    lines.append(f"Code: commit `{commit}`. Machine: {platform.node()}, {os.cpu_count()} cores "
                 f"(shared; the loop runs in virtual time, so the times below do not depend on the load).")
    lines.append("")
    lines.append(spec.get("description", "").strip())
    lines.append("")
    lines.append("Columns: *time* = run.json `total_time_s` (start to arrival at the goal, at rest); "
                 "*bound* = L / v_max + v_max / a_max with v_max = max_vel_x, a_max = acc_lim_x and L the "
                 "shortest route of the robot's inscribed circle on the known map plus the unknown boxes "
                 "(grid A* through `kinonav plan --planner grid_astar` on the map with the boxes drawn in, "
                 "its cell path pulled taut: see the docstring of benchmarks/closed_loop.py; L_grid is the "
                 "grid A* length itself); *planned* = duration of the first global plan (run.json `plans[0]`, "
                 "made at t = 0 from the start on the costmap of the known map and the first scan); "
                 "*min clear.* = least distance from the footprint to the true world (boxes and walkers "
                 "included); *< 0.05 / < 0.3 / ≥ 0.7 m/s* = executed seconds below 0.05 m/s (standing), "
                 "below 0.3 m/s and at 0.7 m/s or more (run.csv, |v|).")
    lines.append("")
    lines.append("| scenario | map | walker | result | time [s] | L_grid [m] | L [m] | bound [s] | time / bound | "
                 "planned [s] | time / planned | first plan [m] | executed [m] | collisions | min clear. [m] | "
                 "replans | planner failures | < 0.05 m/s [s] | < 0.3 m/s [s] | ≥ 0.7 m/s [s] |")
    lines.append("|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r, m in zip(results, measures):
        run = r["run"]
        walker = "yes" if r["scenario"].get("moving_obstacles") else "no"
        mapName = os.path.splitext(os.path.basename(r["scenario"]["map"]))[0]
        lines.append(f"| {r['entry']['name']} | {mapName} | {walker} | {outcome(run)} | {m['time']:.1f} | "
                     f"{r['L_grid']:.2f} | {r['L']:.2f} | {m['bound']:.1f} | **{m['ratio_bound']:.2f}** | "
                     f"{m['planned']:.1f} | **{m['ratio_planned']:.2f}** | {m['first_plan_length']:.1f} | "
                     f"{run['length_m']:.1f} | {run['collisions']} | {run['min_clearance_m']:.3f} | {run['replans']} | {run.get('planner_failures', 0)} | "
                     f"{m['standing_s']:.1f} | {m['slow_s']:.1f} | {m['fast_s']:.1f} |")
    lines.append("")
    rb = [m["ratio_bound"] for m in measures]
    rp = [m["ratio_planned"] for m in measures]
    ok = sum(1 for r in results if r["run"]["success"])
    coll = sum(r["run"]["collisions"] for r in results)

    def verdict(value, target):
        return "met" if value <= target else "not met"

    lines.append("Summary (all scenarios; a run that did not arrive counts with its time at the end of the run):")
    lines.append("")
    failures = sum(r["run"].get("planner_failures", 0) for r in results)
    lines.append(f"- arrived without collision: {ok} of {len(results)}; collisions in all runs: {coll} (target 0); "
                 f"global planner failures in all runs: {failures}")
    lines.append(f"- time / bound: median **{statistics.median(rb):.2f}** (target ≤ {TARGETS['bound_median']}: "
                 f"{verdict(statistics.median(rb), TARGETS['bound_median'])}), worst **{max(rb):.2f}** "
                 f"(target ≤ {TARGETS['bound_worst']}: {verdict(max(rb), TARGETS['bound_worst'])})")
    lines.append(f"- time / planned: median **{statistics.median(rp):.2f}** (target ≤ {TARGETS['planned_median']}: "
                 f"{verdict(statistics.median(rp), TARGETS['planned_median'])}), worst **{max(rp):.2f}**")
    lines.append("")
    lines.append("Where the time goes (benchmarks/closed_loop_breakdown.py on each run): the time lost against "
                 "walking the executed path at max_vel_x, dt * (1 - v / v_max) summed, charged per instant to the "
                 "first cause that holds: *stopped* (< 0.05 m/s and < 0.05 rad/s), *turning* (|yaw rate| ≥ "
                 "0.2 rad/s), *near* (footprint clearance to the true world < 0.4 m), *after replan* (within 2 s "
                 "of an adopted replan), *ramps* (the first and last v_max / a_max + 1 s), *open* (anything else: "
                 "slow walking in open space). *ideal* = executed length / v_max + v_max / a_max.")
    lines.append("")
    causes = list(breakdowns[0]["lost"].keys())
    lines.append("| scenario | time [s] | ideal [s] | lost [s] | " + " | ".join(f"{k} [s]" for k in causes) + " |")
    lines.append("|---|" + "---:|" * (3 + len(causes)))
    for r, b in zip(results, breakdowns):
        lines.append(f"| {r['entry']['name']} | {b['time']:.1f} | {b['ideal']:.1f} | {sum(b['lost'].values()):.1f} | " +
                     " | ".join(f"{b['lost'][k]:.1f}" for k in causes) + " |")
    total = {k: sum(b["lost"][k] for b in breakdowns) for k in causes}
    lines.append(f"| all | {sum(b['time'] for b in breakdowns):.1f} | {sum(b['ideal'] for b in breakdowns):.1f} | "
                 f"{sum(total.values()):.1f} | " + " | ".join(f"{total[k]:.1f}" for k in causes) + " |")
    lines.append("")
    lines.append("Speed along the route (left: the executed route coloured by speed over the known map with the "
                 "boxes, the shortest route L dashed, walker tracks dotted; right: speed against the distance "
                 "walked, replans as grey lines):")
    lines.append("")
    for r in results:
        lines.append(f"![{r['entry']['name']}](closed_loop_{r['entry']['name']}.png)")
    lines.append("")
    return "\n".join(lines)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(root, "build"))
    ap.add_argument("--out", default=os.path.join(root, "out", "closed_loop"))
    ap.add_argument("--spec", default=os.path.join(here, "closed_loop.yaml"))
    ap.add_argument("--results", default=os.path.join(here, "results"),
                    help="where closed_loop.md and the pictures go")
    ap.add_argument("--only", nargs="*", help="run only these scenarios (by name)")
    ap.add_argument("--jobs", type=int, default=1, help="scenarios run in parallel (virtual time: same results)")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the runs already in OUT (run.json present): only the bounds, table and pictures")
    ap.add_argument("--planner-param", action="append", default=[], metavar="KEY=VALUE",
                    help="global planner parameter for every run (repeatable), e.g. model=isotropic")
    args = ap.parse_args()
    for kv in args.planner_param:
        if "=" not in kv or kv.startswith("="):
            ap.error(f"--planner-param: expected KEY=VALUE, got '{kv}'")
    with open(args.spec) as f:
        spec = yaml.safe_load(f)
    kinonav = os.path.join(args.build, "kinonav")
    if not os.access(kinonav, os.X_OK):
        sys.exit(f"{kinonav}: not built (cmake --build {args.build} --target kinonav_cli)")
    entries = [e for e in spec["scenarios"] if not args.only or e["name"] in args.only]
    if not entries:
        sys.exit(f"{args.spec}: no scenario selected")
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = []
        for e in entries:
            futures.append(pool.submit(runOne, kinonav, root, e, args.out, spec.get("frame_period", 0), args.reuse,
                                       args.planner_param))
        results = [f.result() for f in futures]
    measures = [measure(r) for r in results]
    os.makedirs(args.results, exist_ok=True)
    for r, m in zip(results, measures):
        picture(r, m, os.path.join(args.results, f"closed_loop_{r['entry']['name']}.png"))
    commit = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                           text=True).stdout.strip()
    breakdowns = [closed_loop_breakdown.breakdown(r["dir"]) for r in results]
    text = report(results, measures, breakdowns, spec, args, commit + (" (with uncommitted changes)" if dirty else ""))
    with open(os.path.join(args.results, "closed_loop.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump([{"name": r["entry"]["name"], "L_grid_m": r["L_grid"], "L_m": r["L"],
                    **{k: v for k, v in m.items() if k not in ("csv", "speed")},
                    **{k: v for k, v in r["run"].items() if k not in ("cycles", "events")}}
                   for r, m in zip(results, measures)], f, indent=2)
    print(text)


if __name__ == "__main__":
    main()
