"""Bad input raises kinonav.InputError with the CLI's message (file, field, value)."""

import re
import subprocess

import pytest

import kinonav


def cli_error(cli, *args):
    r = subprocess.run([cli, *args], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    prefix = "kinonav " + args[0] + ": "
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith(prefix), r.stderr
    return line[len(prefix):]


def test_bad_robot_file_message_equals_the_cli(cli, source_dir, tmp_path, map20):
    text = (source_dir / "robots/jueying_mini.yaml").read_text()
    bad = tmp_path / "bad_robot.yaml"
    bad.write_text(re.sub(r"^max_vel_x:.*$", "max_vel_x: -1.0", text, count=1, flags=re.M))
    assert bad.read_text() != text
    with pytest.raises(kinonav.InputError) as e:
        kinonav.load_robot(str(bad))
    message = cli_error(cli, "plan", "--robot", str(bad), "--map", str(source_dir / "maps/polygon_world_20m.yaml"),
                        "--start", "2,2", "--goal", "8,6")
    assert str(e.value) == message
    assert str(bad) in message and "max_vel_x" in message
    assert isinstance(e.value, ValueError)


def test_missing_map_message_equals_the_cli(cli, tmp_path):
    missing = str(tmp_path / "no_such_map.yaml")
    with pytest.raises(kinonav.InputError) as e:
        kinonav.load_map(missing)
    assert str(e.value) == cli_error(cli, "costmap", "--map", missing)


def test_unknown_planner_and_bad_parameter(cli, source_dir, robot, map20):
    with pytest.raises(kinonav.InputError) as e:
        kinonav.plan(map20, robot, start=(2, 2), goal=(8, 6), planner="no_such_planner")
    assert str(e.value) == cli_error(cli, "plan", "--planner", "no_such_planner", "--start", "2,2", "--goal", "8,6",
                                     "--map", str(source_dir / "maps/polygon_world_20m.yaml"))
    with pytest.raises(kinonav.InputError) as e:
        kinonav.plan(map20, robot, start=(2, 2), goal=(8, 6), params={"no_such_parameter": 1})
    assert "no_such_parameter" in str(e.value)
    assert str(e.value) == cli_error(cli, "plan", "--param", "no_such_parameter=1", "--start", "2,2", "--goal", "8,6",
                                     "--map", str(source_dir / "maps/polygon_world_20m.yaml"))


def test_bad_query_values_name_the_field(robot, map20):
    with pytest.raises(kinonav.InputError, match="field 'start'"):
        kinonav.plan(map20, robot, start=(2, 2, 0, 1), goal=(8, 6))
    with pytest.raises(kinonav.InputError, match="field 'time_limit'"):
        kinonav.plan(map20, robot, start=(2, 2), goal=(8, 6), time_limit=0)
    with pytest.raises(kinonav.InputError, match="field 'space'"):
        kinonav.plan(map20, robot, start=(2, 2), goal=(8, 6), planner="grid_astar", space="se3")
    with pytest.raises(kinonav.InputError, match="field 'model'"):
        kinonav.plan(map20, robot, start=(2, 2), goal=(8, 6), planner="grid_astar", model="omni")
    with pytest.raises(kinonav.InputError, match="teb"):
        kinonav.plan(map20, robot, start=(2, 2), goal=(8, 6), optimize="teb", teb_model="tank")
    with pytest.raises(TypeError):
        kinonav.plan("not a map", robot, start=(2, 2), goal=(8, 6))


def test_goal_in_collision_raises_no_solution(cli, source_dir, robot, map20):
    x, y = 3.5, 16.0  # inside an obstacle of the 20 m polygon world
    assert map20.costmap(robot).cost([x, y])[()] == kinonav.COST_LETHAL
    with pytest.raises(kinonav.NoSolutionError) as e:
        kinonav.plan(map20, robot, start=(2, 2), goal=(x, y))
    assert isinstance(e.value, RuntimeError)
    r = subprocess.run([cli, "plan", "--map", str(source_dir / "maps/polygon_world_20m.yaml"), "--start", "2,2",
                        "--goal", f"{x},{y}"], capture_output=True, text=True)
    assert r.returncode == 3
    assert r.stderr.strip().splitlines()[-1] == "kinonav plan: no solution: " + str(e.value)
