"""kinonav: kinodynamic planning (Kinodynamic A*, any OMPL planner of the registry), TEB
refinement, closed-loop simulation and benchmarks, from Python with NumPy.

The module wraps the C++ library (the same functions the ``kinonav`` command line calls); see
docs/python.md. Errors in input raise :class:`InputError` (a ValueError) with the CLI's message
naming file, field and value; :class:`NoSolutionError` (a RuntimeError) when no path exists.
"""

import os as _os

from . import _paths
from ._kinonav import *  # noqa: F401,F403
from ._kinonav import (  # noqa: F401  (the stable names, listed for readers and linters)
    Costmap,
    InputError,
    Map,
    NoSolutionError,
    Plan,
    Refinement,
    Robot,
    Run,
    add_plugin_directory,
    benchmark,
    load_map,
    load_plugin,
    load_robot,
    plan,
    planners,
    refine,
    set_log_level,
    simulate,
)

#: Folder of the bundled robots/ and maps/ (the source tree, or <prefix>/share/kinonav when installed).
DATA_DIR = _paths.data_dir(_os.path.dirname(__file__))

# Bare plugin names are also looked up beside this package (build tree or install prefix).
for _dir in _paths.plugin_dirs(_os.path.dirname(__file__)):
    if _os.path.isdir(_dir):
        add_plugin_directory(_dir)

TRAJECTORY_FIELDS = ("t", "x", "y", "yaw", "vx", "vy", "wz", "ax", "ay")


def data_path(*parts):
    """A file of the bundled data, e.g. ``data_path("robots", "jueying_mini.yaml")``."""
    return _os.path.join(DATA_DIR, *parts)
