"""Run by RunInstalledPackage.cmake with only the installed package importable: argv[1] = the prefix."""

import os
import sys

prefix = os.path.realpath(sys.argv[1])

import kinonav  # noqa: E402


def under_prefix(path):
    return os.path.realpath(path).startswith(prefix + os.sep)


assert under_prefix(kinonav.__file__), kinonav.__file__
assert under_prefix(kinonav.DATA_DIR), kinonav.DATA_DIR
robot = kinonav.load_robot(kinonav.data_path("robots", "jueying_mini.yaml"))
grid = kinonav.load_map(kinonav.data_path("maps", "polygon_world_20m.yaml"))
name = kinonav.load_plugin("kinodynamic_astar")  # bare name: the installed plugin directory
origin = {p["name"]: p for p in kinonav.planners()}[name]["origin"]
assert under_prefix(origin), origin
plan = kinonav.plan(grid, robot, start=(2.0, 2.0), goal=(8.0, 6.0), planner=name)
assert plan.report["status"] == "exact", plan.report
print(f"planner {name} from {origin}")
print(f"solved: {len(plan.trajectory)} samples, {plan.report['duration_s']:.2f} s")
