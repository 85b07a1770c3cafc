#!/usr/bin/env python3
"""The viewer page (view.html) of a real plan, run or benchmark, opened in headless Chromium.

    viewer_test.py KIND --kinonav BUILD/kinonav --work DIR [--screenshot FILE]

KIND: plan (the bundled demo query), plan-approximate (a planner stopped by its time limit),
run (a short closed loop with a box the map does not know and a walker), run-timeout (the same
loop stopped by its time limit before arriving), bench (a small benchmark in which one planner
(Kinodynamic A* allowed one expansion and no analytic shot) never solves). Each makes its data with the kinonav program, then checks in the browser: no
console errors, exceptions or network requests besides the page; the outcome is stated; the slider
at t puts the robot at the trajectory's pose at t (read back through window.kinonavViewer and
compared with trajectory.csv / run.csv); the layer toggles change the drawing (and restore it);
play advances the time; a screenshot is not blank. Chromium missing is a failure (CI installs it)."""

import argparse
import csv
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from headless_chromium import Chromium, distinct_colours, find_chromium  # noqa: E402

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)
    return condition


def kinonav(binary, args, expect):
    r = subprocess.run([binary] + args, capture_output=True, text=True, timeout=300)
    if r.returncode not in expect:
        raise SystemExit("kinonav %s exited %d (expected %s):\n%s%s" % (" ".join(args), r.returncode, expect, r.stdout, r.stderr))
    return r


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in row.items()} for row in rows]


def interpolate(rows, t):
    """The pose at t between the two samples around it (the page interpolates the same way)."""
    if t <= rows[0]["t"]:
        return rows[0]
    for a, b in zip(rows, rows[1:]):
        if a["t"] <= t <= b["t"]:
            f = (t - a["t"]) / (b["t"] - a["t"]) if b["t"] > a["t"] else 0.0
            dyaw = math.atan2(math.sin(b["yaw"] - a["yaw"]), math.cos(b["yaw"] - a["yaw"]))
            return {"t": t, "x": a["x"] + f * (b["x"] - a["x"]), "y": a["y"] + f * (b["y"] - a["y"]), "yaw": a["yaw"] + f * dyaw}
    return rows[-1]


def angle_diff(a, b):
    return abs(math.atan2(math.sin(a - b), math.cos(a - b)))


def open_page(browser, page):
    browser.open(page)
    browser.wait_for("window.kinonavViewer && (window.kinonavViewer.ready || window.kinonavViewer.errors.length > 0)")
    check(browser.evaluate("window.kinonavViewer.ready") is True, "the page did not finish drawing: %s" % browser.evaluate("window.kinonavViewer.errors"))


def common_checks(browser, page, screenshot):
    check(browser.errors() == [], "console errors / exceptions / failed loads: %s" % browser.errors())
    check(browser.evaluate("window.kinonavViewer.errors") == [], "errors the page caught: %s" % browser.evaluate("window.kinonavViewer.errors"))
    others = [u for u in browser.requests() if u != browser.url and not u.startswith("data:")]
    check(others == [], "the page asked for more than itself: %s" % others)
    # Layer toggles: every costmap layer changes the drawing, and switching it back restores it.
    base = browser.evaluate("window.kinonavViewer.mapChecksum()")
    for layer in ("lethal", "inscribed", "inflated"):
        browser.evaluate("window.kinonavViewer.setLayer('%s', false)" % layer)
        off = browser.evaluate("window.kinonavViewer.mapChecksum()")
        check(off != base, "switching off layer '%s' did not change the map" % layer)
        checked = browser.evaluate("document.querySelector('input[data-layer=\"%s\"]').checked" % layer)
        check(checked is False, "the '%s' checkbox does not follow the layer" % layer)
        browser.evaluate("window.kinonavViewer.setLayer('%s', true)" % layer)
        check(browser.evaluate("window.kinonavViewer.mapChecksum()") == base, "switching '%s' back on did not restore the map" % layer)
    # The checkbox itself (a user's click) toggles the layer too.
    browser.evaluate("document.querySelector('input[data-layer=\"inflated\"]').click()")
    check(browser.evaluate("window.kinonavViewer.mapChecksum()") != base, "clicking the 'inflated' checkbox did not change the map")
    browser.evaluate("document.querySelector('input[data-layer=\"inflated\"]').click()")
    png = browser.screenshot(screenshot)
    small = browser.send("Page.captureScreenshot", {"format": "png", "clip": {"x": 0, "y": 0, "width": 1400, "height": 900, "scale": 0.25}})
    import base64
    colours = distinct_colours(base64.b64decode(small["data"]), step=1)
    check(len(png) > 20000, "screenshot %s is only %d bytes" % (screenshot, len(png)))
    check(len(colours) > 50, "screenshot looks blank: %d distinct colours" % len(colours))
    print("page %s: %d bytes, screenshot %s (%d colours)" % (page, os.path.getsize(page), screenshot, len(colours)))


def timed_checks(browser, rows, kind):
    check(browser.evaluate("window.kinonavViewer.kind") == kind, "kind is not %s" % kind)
    t0, t1 = rows[0]["t"], rows[-1]["t"]
    times = [t0, t1] + [t0 + (t1 - t0) * f for f in (0.1, 0.33, 0.5, 0.77, 0.9)]
    times += [rows[len(rows) // 3]["t"], 0.5 * (rows[len(rows) // 2]["t"] + rows[len(rows) // 2 + 1]["t"])]
    sums = set()
    for t in times:
        got = browser.evaluate("window.kinonavViewer.setTime(%r); JSON.stringify(window.kinonavViewer.robotPose())" % t)
        import json
        pose = json.loads(got)
        want = interpolate(rows, t)
        ok = abs(pose["x"] - want["x"]) < 2e-3 and abs(pose["y"] - want["y"]) < 2e-3 and angle_diff(pose["yaw"], want["yaw"]) < 2e-3
        check(ok, "at t=%.3f the page shows the robot at %s, the trajectory has (%.4f, %.4f, %.4f)" % (t, pose, want["x"], want["y"], want["yaw"]))
        slider = float(browser.evaluate("document.getElementById('kv-time').value"))
        check(abs(slider - t) < 1e-6, "the slider is at %s, not at t=%s" % (slider, t))
        sums.add(browser.evaluate("window.kinonavViewer.mapChecksum()"))
    check(len(sums) >= 3, "moving the slider did not move the drawing (%d distinct pictures)" % len(sums))
    # The slider as a user drags it.
    mid = 0.5 * (t0 + t1)
    browser.evaluate("var s = document.getElementById('kv-time'); s.value = %r; s.dispatchEvent(new Event('input'))" % mid)
    check(abs(browser.evaluate("window.kinonavViewer.time()") - mid) < 1e-6, "the slider's input event did not set the time")
    # Step and play.
    browser.evaluate("window.kinonavViewer.setTime(%r)" % t0)
    browser.evaluate("document.getElementById('kv-step').click()")
    check(browser.evaluate("window.kinonavViewer.time()") > t0, "step did not advance the time")
    browser.evaluate("document.getElementById('kv-speed').value = '16'; document.getElementById('kv-speed').dispatchEvent(new Event('change'))")
    browser.evaluate("window.kinonavViewer.setTime(%r); document.getElementById('kv-play').click()" % t0)
    browser.wait_for("window.kinonavViewer.time() > %r" % (t0 + 0.2), timeout=10)
    browser.evaluate("document.getElementById('kv-play').click()")
    browser.evaluate("window.kinonavViewer.setTime(%r)" % (t0 + 0.3 * (t1 - t0)))


def outcome(browser):
    return browser.evaluate("document.getElementById('kv-outcome').textContent"), browser.evaluate(
        "Array.from(document.querySelectorAll('.kv-banner')).map(function (b) { return b.textContent; }).join(' | ')")


def run_scenario(work, goal_time_limit):
    path = os.path.join(work, "scenario.yaml")
    with open(path, "w") as f:
        f.write("map: %s\nrobot: %s\n" % (os.path.join(SOURCE, "maps/polygon_world_30m.yaml"), os.path.join(SOURCE, "robots/jueying_mini.yaml")))
        f.write("start: {x: 2.0, y: 2.0, yaw: 0.0}\ngoal: {x: 4.5, y: 2.0, yaw: 0.0}\n"
                "world: {add: [{box: {center: [3.5, 3.3], size: [0.4, 0.4]}}]}\n"
                "moving_obstacles:\n  - {name: walker, disc: {radius: 0.25}, waypoints: [[3.0, 4.2], [5.5, 4.2]], speed: 0.3}\n"
                "time_limit: %g\nseed: 3\n" % goal_time_limit)
    return path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", choices=["plan", "plan-approximate", "run", "run-timeout", "bench"])
    ap.add_argument("--kinonav", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--screenshot")
    a = ap.parse_args()
    find_chromium()  # missing: an error, not a skip
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    out = os.path.join(a.work, "out")
    shot = a.screenshot or os.path.join(a.work, "screenshot.png")

    if a.kind.startswith("plan"):
        if a.kind == "plan":
            kinonav(a.kinonav, ["plan", "--out", out], [0])
        else:
            kinonav(a.kinonav, ["plan", "--out", out, "--planner", "sst", "--time-limit", "0.01"], [3])
        rows = read_csv(os.path.join(out, "trajectory.csv"))
        with Chromium() as b:
            open_page(b, os.path.join(out, "view.html"))
            badge, banners = outcome(b)
            if a.kind == "plan":
                check(badge == "exact", "the outcome says %r, not exact" % badge)
            else:
                check(badge == "approximate" and "approximate solution" in banners, "an approximate plan is not shown as such: %r / %r" % (badge, banners))
            timed_checks(b, rows, "plan")
            common_checks(b, os.path.join(out, "view.html"), shot)
    elif a.kind.startswith("run"):
        timeout = a.kind == "run-timeout"
        scenario = run_scenario(a.work, 2.0 if timeout else 30.0)
        kinonav(a.kinonav, ["simulate", scenario, "--out", out, "--frame-period", "0"], [3] if timeout else [0])
        rows = read_csv(os.path.join(out, "run.csv"))
        with Chromium() as b:
            open_page(b, os.path.join(out, "view.html"))
            badge, banners = outcome(b)
            if timeout:
                check(badge == "timeout" and "timeout" in banners, "a run that timed out is not shown as such: %r / %r" % (badge, banners))
            else:
                check(badge == "success" and banners == "", "a successful run shows %r / %r" % (badge, banners))
            timed_checks(b, rows, "run")
            # The walker is drawn where it is at the cursor time: its layer changes the picture.
            with_walker = b.evaluate("window.kinonavViewer.mapChecksum()")
            b.evaluate("window.kinonavViewer.setLayer('moving', false)")
            check(b.evaluate("window.kinonavViewer.mapChecksum()") != with_walker, "the moving-obstacle layer draws nothing")
            b.evaluate("window.kinonavViewer.setLayer('moving', true)")
            b.evaluate("window.kinonavViewer.setLayer('world', false)")
            check(b.evaluate("window.kinonavViewer.mapChecksum()") != with_walker, "the box the map does not know is not drawn")
            b.evaluate("window.kinonavViewer.setLayer('world', true)")
            plots = b.evaluate("document.querySelectorAll('canvas.kv-plot').length")
            check(plots == 5, "expected 5 plots (velocity, yaw rate, acceleration, compute, clearance), got %s" % plots)
            common_checks(b, os.path.join(out, "view.html"), shot)
    else:
        bench = os.path.join(a.work, "bench.yaml")
        with open(bench, "w") as f:
            f.write("name: viewer\nrobot: %s\nmaps:\n  - file: %s\n" % (os.path.join(SOURCE, "robots/jueying_mini.yaml"), os.path.join(SOURCE, "maps/polygon_world_20m.yaml")))
            f.write("queries:\n  - start: [2.0, 2.0]\n    goal: [8.0, 6.0]\n  - random: {count: 1, seed: 3, min_distance: 5, max_distance: 10, min_clearance: 0.5}\n"
                    "planners:\n  - planner: kinodynamic_astar\n  - planner: rrtstar\n    time_limit: 0.3\n"
                    "  - name: kastar_starved\n    planner: kinodynamic_astar\n    params: {max_expansions: 1, shot_distance: 0.0}\n"
                    "runs: 2\ntime_limit: 5.0\nseed: 1\n")
        kinonav(a.kinonav, ["bench", bench, "--out", out, "--no-plots", "--quiet"], [0])
        page = os.path.join(out, "view.html")
        with Chromium() as b:
            open_page(b, page)
            check(b.evaluate("window.kinonavViewer.kind") == "benchmark", "kind is not benchmark")
            rows = b.evaluate("Array.from(document.querySelectorAll('#kv-bench-table tbody tr')).map(function (r) { return Array.from(r.cells).map(function (c) { return c.textContent; }); })")
            by_name = {r[0]: r for r in rows}
            check(sorted(by_name) == ["kastar_starved", "kinodynamic_astar", "rrtstar"], "planner rows: %s" % rows)
            kastar, starved = by_name.get("kinodynamic_astar", [""] * 7), by_name.get("kastar_starved", [""] * 7)
            check(kastar[1] == "4" and kastar[2] == "100 %", "kinodynamic_astar: 4 runs, all solved expected, got %s" % kastar)
            check(starved[2] == "0 %" and starved[5] == "never solved", "a planner that never solved is not shown as such: %s" % starved)
            boxes = b.evaluate("document.querySelectorAll('#kv-bench-side canvas.kv-plot').length")
            check(boxes >= 7, "expected 6 box plots and the progress plot, got %s canvases" % boxes)
            check("no progress" not in b.evaluate("document.getElementById('kv-bench-side').textContent"),
                  "rrtstar's progress (cost over time) is not drawn")
            # Solutions on the map: every solved run's path (2 problems x 2 runs x 2 solving planners).
            check(b.evaluate("window.kinonavViewer.solutionCount()") == 8, "expected 8 solution paths, got %s" % b.evaluate("window.kinonavViewer.solutionCount()"))
            with_paths = b.evaluate("window.kinonavViewer.mapChecksum()")
            b.evaluate("window.kinonavViewer.setLayer('solutions', false)")
            check(b.evaluate("window.kinonavViewer.mapChecksum()") != with_paths, "the solutions layer draws nothing")
            b.evaluate("window.kinonavViewer.setLayer('solutions', true)")
            first = b.evaluate("window.kinonavViewer.mapChecksum()")
            b.evaluate("window.kinonavViewer.selectProblem(1)")
            runs1 = b.evaluate("Array.from(document.querySelectorAll('#kv-bench-table tbody tr')).map(function (r) { return r.cells[1].textContent; })")
            check(runs1 == ["2", "2", "2"], "problem 1 alone should have 2 runs of each planner, got %s" % runs1)
            check(b.evaluate("window.kinonavViewer.mapChecksum()") != first, "selecting a problem did not change its map's markers")
            common_checks(b, page, shot)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
