"""kinonav.simulate returns run.json's content and the executed states; kinonav.benchmark runs a file."""

import json
import subprocess

import numpy as np
import pytest

import kinonav


@pytest.fixture()
def scenario(source_dir, tmp_path):
    path = tmp_path / "short.yaml"
    path.write_text(f"""map: {source_dir / 'maps/empty_30m.yaml'}
robot: {source_dir / 'robots/jueying_mini.yaml'}
start: {{x: 5.0, y: 15.0, yaw: 0.0}}
goal: {{x: 9.0, y: 15.0, yaw: 0.0}}
planner: {{name: kinodynamic_astar, time_limit: 1.0}}
time_limit: 30
seed: 1
""")
    return str(path)


WALL_CLOCK_KEYS = {"timing", "cycles"}  # measured compute times differ from run to run


def test_simulate_matches_the_cli(cli, scenario, tmp_path):
    run = kinonav.simulate(scenario)
    report = run.report
    assert report["success"] and run.success
    out = tmp_path / "cli"
    subprocess.run([cli, "simulate", scenario, "--out", str(out), "--frame-period", "0"], check=True,
                   capture_output=True)
    cli_report = json.loads((out / "run.json").read_text())
    assert report.keys() == cli_report.keys()
    for key in report.keys() - WALL_CLOCK_KEYS:
        assert report[key] == cli_report[key], key
    executed = run.executed
    assert executed.dtype.names == kinonav.TRAJECTORY_FIELDS
    assert (executed["x"][-1], executed["y"][-1]) == pytest.approx((9.0, 15.0), abs=0.2)
    run.write(str(tmp_path / "py"), pictures=False)
    assert (tmp_path / "py" / "run.csv").read_text() == (out / "run.csv").read_text()
    assert len(run.plans) == len(report["plans"])


def test_simulate_bad_override(scenario):
    with pytest.raises(kinonav.InputError, match="local_planner"):
        kinonav.simulate(scenario, local_planner="dwa")


def test_benchmark_file(source_dir, tmp_path):
    config = tmp_path / "tiny.yaml"
    config.write_text(f"""name: tiny
robot: {source_dir / 'robots/jueying_mini.yaml'}
maps:
  - file: {source_dir / 'maps/polygon_world_20m.yaml'}
queries:
  - start: [2.0, 2.0]
    goal: [8.0, 6.0]
planners:
  - planner: kinodynamic_astar
  - planner: grid_astar
runs: 2
time_limit: 5.0
seed: 1
""")
    result = kinonav.benchmark(str(config), str(tmp_path / "out"))
    assert result["problems"] == 1 and result["runs"] == 4
    assert set(result["planners"]) == {"kinodynamic_astar", "grid_astar"}
    for stats in result["planners"].values():
        assert stats["runs"] == 2 and stats["solved_percent"] == 100.0
    import sqlite3

    with sqlite3.connect(result["database"]) as db:
        assert db.execute("select count(*) from runs").fetchone()[0] == 4
