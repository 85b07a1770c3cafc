"""A planner plugin loads into the registry; planning in two Python threads is safe and releases the GIL."""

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


def test_two_threads_planning_at_once_get_the_sequential_results(robot, map20):
    # Plans in two threads run at the same time (the GIL is released while planning, as the test
    # above shows), so shared state inside kinonav would show as different trajectories. Whether
    # two threads are faster than one is a speed question, which the benchmarks answer, not a test
    # on a shared machine.
    costmap = map20.costmap(robot)
    sequential = {}
    plan_all(costmap, robot, sequential, "a")
    for _ in range(4):
        results = {}
        threads = [threading.Thread(target=plan_all, args=(costmap, robot, results, k)) for k in ("c", "d")]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for k in ("c", "d"):
            assert len(results[k]) == len(QUERIES)
            assert all(np.array_equal(x, y) for x, y in zip(sequential["a"], results[k]))
