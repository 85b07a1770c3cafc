"""kinonav.plan equals `kinonav plan` (trajectory.csv to the last digit, plan.json's keys and values)."""

import json
import subprocess

import numpy as np
import pytest

import kinonav

# Queries on the bundled 20 m polygon world: the default front end, an omni query with yaws and a
# start velocity, a geometric planner, the plan-then-refine planner, and the TEB back end with a via
# point. TEB's default wall-clock budget (time_budget = 0.1 s) makes its result depend on the
# machine's load (and a process's first, slower solve on it): these queries turn it off.
QUERIES = [
    dict(start=(2.0, 2.0), goal=(8.0, 6.0)),
    dict(start=(2.0, 2.0, 0.5, 0.2, 0.1), goal=(8.0, 6.0, 1.0)),
    dict(start=(2.0, 2.0), goal=(8.0, 6.0), planner="grid_astar"),
    dict(start=(2.0, 2.0), goal=(8.0, 6.0), planner="teb_refine", params={"time_budget": 0}),
    dict(start=(2.0, 2.0), goal=(8.0, 6.0), optimize="teb", via=[(5.0, 2.5)], teb_params={"time_budget": 0}),
    dict(start=(2.0, 2.0), goal=(8.0, 6.0), params={"lambda_heuristic": 1.5}, rho=2.0),
    dict(start=(2.0, 2.0, 0.0), goal=(8.0, 6.0, 1.57), hard_constraint="footprint", hard_margin=0.1),
]


def cli_args(q):
    args = ["--start", ",".join(map(repr, q["start"])), "--goal", ",".join(map(repr, q["goal"]))]
    if "planner" in q:
        args += ["--planner", q["planner"]]
    for k, v in q.get("params", {}).items():
        args += ["--param", f"{k}={v}"]
    if "rho" in q:
        args += ["--rho", repr(q["rho"])]
    if "hard_constraint" in q:
        args += ["--hard-constraint", q["hard_constraint"], "--hard-margin", repr(q["hard_margin"])]
    if q.get("optimize"):
        args += ["--optimize", q["optimize"]]
    for k, v in q.get("teb_params", {}).items():
        args += ["--teb-param", f"{k}={v}"]
    for v in q.get("via", []):
        args += ["--via", ",".join(map(repr, v))]
    return args


def csv_lines(trajectory):
    # Trajectory::writeCsv prints 10 significant digits (std::setprecision(10)), i.e. '%.10g'.
    return ["t,x,y,yaw,vx,vy,wz,ax,ay"] + [
        ",".join("%.10g" % s[f] for f in kinonav.TRAJECTORY_FIELDS) for s in trajectory
    ]


@pytest.mark.parametrize("query", QUERIES, ids=lambda q: q.get("planner", "kinodynamic_astar") + ("+teb" if q.get("optimize") else "") + f"-{len(q['start'])}" + ("-" + q["hard_constraint"] if "hard_constraint" in q else ""))
def test_plan_equals_cli(query, cli, source_dir, robot, map20, tmp_path):
    out = tmp_path / "cli"
    subprocess.run([cli, "plan", "--map", str(source_dir / "maps/polygon_world_20m.yaml"),
                    "--robot", str(source_dir / "robots/jueying_mini.yaml"), "--out", str(out)] + cli_args(query),
                   check=True, capture_output=True)
    plan = kinonav.plan(map20, robot, **query)

    cli_csv = (out / "trajectory.csv").read_text().splitlines()
    assert csv_lines(plan.trajectory) == cli_csv
    plan.write_csv(str(tmp_path / "py.csv"))
    assert (tmp_path / "py.csv").read_bytes() == (out / "trajectory.csv").read_bytes()

    cli_report = json.loads((out / "plan.json").read_text())
    report = plan.report
    assert report.keys() == cli_report.keys()
    for key in cli_report:
        if key in ("planning_time_s",):
            continue
        if key == "teb":
            assert {k: v for k, v in report[key].items() if k != "time_s"} == \
                   {k: v for k, v in cli_report[key].items() if k != "time_s"}
        else:
            assert report[key] == cli_report[key], key


def test_trajectory_is_a_read_only_view_with_the_csv_columns(robot, map20):
    plan = kinonav.plan(map20, robot, start=(2.0, 2.0), goal=(8.0, 6.0))
    traj = plan.trajectory
    assert traj.dtype.names == kinonav.TRAJECTORY_FIELDS
    assert all(traj.dtype[f] == np.float64 for f in traj.dtype.names)
    assert not traj.flags.writeable
    assert traj.base is not None  # a view into the plan's samples, not a copy
    del plan  # the view keeps the plan alive
    assert traj["x"][0] == 2.0 and traj["y"][0] == 2.0
    assert np.all(np.diff(traj["t"]) > 0)
    assert abs(traj["x"][-1] - 8.0) <= 0.1 + 1e-9 and abs(traj["y"][-1] - 6.0) <= 0.1 + 1e-9


def test_plan_accepts_a_costmap_and_returns_the_tree(robot, map20):
    costmap = map20.costmap(robot)
    a = kinonav.plan(costmap, robot, start=(2.0, 2.0), goal=(8.0, 6.0))
    b = kinonav.plan(map20, robot, start=(2.0, 2.0), goal=(8.0, 6.0))
    assert np.array_equal(a.trajectory, b.trajectory)
    assert a.tree.ndim == 2 and a.tree.shape[1] == 4 and len(a.tree) > 0


def test_refine_returns_a_band_within_the_limits(robot, map20):
    plan = kinonav.plan(map20, robot, start=(2.0, 2.0), goal=(8.0, 6.0))
    r = kinonav.refine(map20, robot, plan.trajectory, model="omni")
    traj = r.trajectory
    assert traj.dtype.names == kinonav.TRAJECTORY_FIELDS
    assert (traj["x"][0], traj["y"][0]) == pytest.approx((2.0, 2.0), abs=1e-6)
    assert (traj["x"][-1], traj["y"][-1]) == pytest.approx((8.0, 6.0), abs=0.15)
    assert r.report["model"] == "omni"
    assert len(r.band) == r.report["poses"]
    assert r.report["collision_free"]
    # Body-frame speeds of the refined samples, measured here, within the robot file's limits.
    c, s = np.cos(traj["yaw"]), np.sin(traj["yaw"])
    forward, lateral = c * traj["vx"] + s * traj["vy"], -s * traj["vx"] + c * traj["vy"]
    slack = 1.02
    assert forward.max() <= robot.max_vel_x * slack and -forward.min() <= robot.max_vel_x_backwards * slack + 1e-9
    assert np.abs(lateral).max() <= robot.max_vel_y * slack
    assert np.abs(traj["wz"]).max() <= robot.max_vel_theta * slack
    for name, check in r.report["limits"].items():
        assert check["peak"] <= check["limit"] * slack, name
    # The diff-drive band on the same input, as `--teb-model diff`.
    d = kinonav.refine(map20, robot, plan.trajectory, model="diff", params={"no_inner_iterations": 4})
    assert d.report["model"] == "diff"
