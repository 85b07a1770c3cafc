"""Paths for the kinonav Python tests; CTest sets them (tests/python/tests.cmake)."""

import os
import pathlib

import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        pytest.skip(f"{name} is not set (run the tests through ctest -L python)")
    return value


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(_env("KINONAV_SOURCE_DIR"))


@pytest.fixture(scope="session")
def cli():
    return _env("KINONAV_CLI")


@pytest.fixture(scope="session")
def plugin_dir():
    return pathlib.Path(_env("KINONAV_PLUGIN_DIR"))


@pytest.fixture(scope="session")
def kinonav_module():
    import kinonav

    return kinonav


@pytest.fixture(scope="session")
def robot(kinonav_module, source_dir):
    return kinonav_module.load_robot(str(source_dir / "robots" / "jueying_mini.yaml"))


@pytest.fixture(scope="session")
def map20(kinonav_module, source_dir):
    return kinonav_module.load_map(str(source_dir / "maps" / "polygon_world_20m.yaml"))
