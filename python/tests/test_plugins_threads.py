"""A planner plugin loads into the registry; planning in two Python threads runs concurrently."""

import threading
import time

import numpy as np

import kinonav


def test_plugin_loads_and_plans(plugin_dir, robot, map20):
    path = str(plugin_dir / "kinonav_grid_astar.so")
    name = kinonav.load_plugin(path)
    assert name == "grid_astar"
    entry = {p["name"]: p for p in kinonav.planners()}[name]
    assert entry["origin"] == path and entry["kind"] == "geometric" and entry["version"]
    plan = kinonav.plan(map20, robot, start=(2.0, 2.0), goal=(8.0, 6.0), planner=name)
    assert plan.report["status"] == "exact" and plan.report["planner"] == name
    # A bare name is searched beside the package (build tree: build/plugins).
    assert kinonav.load_plugin("kinodynamic_astar") == "kinodynamic_astar"


def test_missing_plugin_raises_input_error(tmp_path):
    missing = str(tmp_path / "kinonav_nothing.so")
    try:
        kinonav.load_plugin(missing)
    except kinonav.InputError as e:
        assert missing in str(e)
    else:
        raise AssertionError("no InputError")


QUERIES = [((2.0, 2.0), (8.0, 6.0)), ((2.0, 2.0), (16.0, 12.0)), ((17.0, 2.0), (3.0, 12.0))]


def plan_all(costmap, robot, results, key):
    results[key] = [kinonav.plan(costmap, robot, start=s, goal=g, time_limit=10.0).trajectory for s, g in QUERIES]


def test_python_runs_while_a_plan_is_being_made(robot, map20):
    # While another thread is inside kinonav.plan, this thread keeps running Python code: the GIL is
    # released. (Held, no Python would run here between the plan's start and end.)
    costmap = map20.costmap(robot)
    window = {}

    def work():
        window["start"] = time.perf_counter()
        kinonav.plan(costmap, robot, start=(2.0, 2.0), goal=(16.0, 12.0), time_limit=10.0)
        window["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    stamps = []
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    start, end = window["start"], window["end"]
    inner = [t for t in stamps if start + 0.25 * (end - start) < t < end - 0.25 * (end - start)]
    assert end - start > 0.02
    assert len(inner) > 100, (len(inner), end - start)


def test_two_threads_plan_at_once_and_faster_than_in_sequence(robot, map20):
    # Planning releases the GIL, so two threads' plans overlap on two cores. The ratio needs the two
    # cores (CTest runs this test alone, RUN_SERIAL); the machine is shared with other builds, so the
    # bound has slack (ideal 0.5, one after the other 1.0) and the best of up to eight rounds counts.
    costmap = map20.costmap(robot)
    plan_all(costmap, robot, {}, "warm-up")
    best_ratio = None
    for _ in range(8):
        results = {}
        t0 = time.perf_counter()
        plan_all(costmap, robot, results, "a")
        plan_all(costmap, robot, results, "b")
        sequential = time.perf_counter() - t0
        threads = [threading.Thread(target=plan_all, args=(costmap, robot, results, k)) for k in ("c", "d")]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - t0
        # Concurrent plans give the same trajectories as sequential ones.
        for k in ("b", "c", "d"):
            assert all(np.array_equal(x, y) for x, y in zip(results["a"], results[k]))
        ratio = parallel / sequential
        best_ratio = ratio if best_ratio is None else min(best_ratio, ratio)
        if best_ratio < 0.85:
            break
    print(f"two threads / sequential wall time: {best_ratio:.2f}")
    assert best_ratio < 0.85
