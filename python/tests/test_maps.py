"""Map and costmap queries over arrays equal the C++ values (`kinonav costmap --query --json`)."""

import json
import subprocess

import numpy as np
import pytest

import kinonav


def cli_costmap(cli, map_path, robot_path, x, y, *extra):
    out = subprocess.run([cli, "costmap", "--map", map_path, "--robot", robot_path, "--query", f"{x!r},{y!r}", "--json",
                          *extra], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def test_costmap_queries_equal_the_cli(cli, source_dir, robot, map20):
    map_path = str(source_dir / "maps/polygon_world_20m.yaml")
    robot_path = str(source_dir / "robots/jueying_mini.yaml")
    costmap = map20.costmap(robot)
    rng = np.random.default_rng(17)
    # Seeded random points, inside and just outside the map, plus a known free corner.
    points = np.vstack([rng.uniform(-0.5, 20.5, size=(8, 2)), [[2.0, 2.0]]])
    cost, distance, soft = costmap.cost(points), costmap.distance(points), costmap.soft_cost(points)
    for i, (x, y) in enumerate(points):
        q = cli_costmap(cli, map_path, robot_path, x, y)["query"]
        assert (q["cost"], q["distance"], q["soft_cost"]) == (cost[i], distance[i], soft[i]), (x, y)
    # Other costmap parameters reach the C++ costmap (l2, lambda_c of eq. 16).
    other = map20.costmap(robot, inflation_radius=1.2, cost_scaling_factor=2.0)
    x, y = points[0]
    q = cli_costmap(cli, map_path, robot_path, x, y, "--inflation-radius", "1.2", "--cost-scaling", "2.0")["query"]
    assert (q["cost"], q["soft_cost"]) == (other.cost([x, y])[()], other.soft_cost([x, y])[()])


def test_cell_counts_equal_the_cli(cli, source_dir, robot, map20):
    j = cli_costmap(cli, str(source_dir / "maps/polygon_world_20m.yaml"), str(source_dir / "robots/jueying_mini.yaml"),
                    1.0, 1.0)
    cells = map20.costmap(robot).cells
    assert cells.shape == (map20.height, map20.width)
    counts = j["cells"]
    assert counts["lethal"] == np.count_nonzero(cells == kinonav.COST_LETHAL)
    assert counts["inscribed"] == np.count_nonzero(cells == kinonav.COST_INSCRIBED)
    assert counts["free"] == np.count_nonzero(cells == 0)


def test_vectorised_queries_equal_cell_lookups_and_keep_the_shape(robot, map20):
    costmap = map20.costmap(robot)
    rng = np.random.default_rng(5)
    points = rng.uniform(0.0, 20.0, size=(3, 7, 2))
    cost = costmap.cost(points)
    assert cost.shape == (3, 7) and cost.dtype == np.uint8
    assert costmap.distance(points).shape == (3, 7)
    assert costmap.distance_gradient(points).shape == (3, 7, 2)
    # cost(x, y) is the cost of the cell containing (x, y).
    ox, oy = map20.origin
    cx = np.floor((points[..., 0] - ox) / map20.resolution).astype(int)
    cy = np.floor((points[..., 1] - oy) / map20.resolution).astype(int)
    assert np.array_equal(cost, costmap.cells[cy, cx])


def test_distance_field_against_brute_force(robot, map20):
    # The distance field's value at a cell centre is the Euclidean distance to the nearest
    # occupied cell (centre to centre) or to the ring just outside the grid, whichever is nearer.
    costmap = map20.costmap(robot)
    occupied = np.argwhere(map20.cells != kinonav.FREE)  # rows cy, columns cx
    res = map20.resolution
    ox, oy = map20.origin
    rng = np.random.default_rng(11)
    cells = rng.integers(0, [map20.width, map20.height], size=(40, 2))
    centres = np.column_stack([ox + (cells[:, 0] + 0.5) * res, oy + (cells[:, 1] + 0.5) * res])
    got = costmap.distance(centres)
    for (cx, cy), d in zip(cells, got):
        nearest = np.sqrt(((occupied[:, 1] - cx) ** 2 + (occupied[:, 0] - cy) ** 2).min()) * res
        border = (min(cx, cy, map20.width - 1 - cx, map20.height - 1 - cy) + 1) * res
        assert d == pytest.approx(min(nearest, border), abs=1e-5)


def test_map_cells_view(map20):
    cells = map20.cells
    assert cells.dtype == np.uint8 and cells.shape == (map20.height, map20.width)
    assert not cells.flags.writeable
    assert set(np.unique(cells)) <= {kinonav.FREE, kinonav.OCCUPIED, kinonav.UNKNOWN}
    xmin, xmax, ymin, ymax = map20.extent
    assert (xmax - xmin, ymax - ymin) == pytest.approx((map20.width * map20.resolution, map20.height * map20.resolution))


def test_movingai_map(tmp_path):
    rows = ["..@.", ".T..", "...."]  # row 0 is the top of the map
    path = tmp_path / "tiny.map"
    path.write_text("type octile\nheight 3\nwidth 4\nmap\n" + "\n".join(rows) + "\n")
    grid = kinonav.load_map(str(path), movingai_resolution=0.5)
    assert (grid.width, grid.height, grid.resolution, grid.origin) == (4, 3, 0.5, (0.0, 0.0))
    expected = np.array([[kinonav.FREE if c == "." else kinonav.OCCUPIED for c in row] for row in reversed(rows)])
    assert np.array_equal(grid.cells, expected)
    with pytest.raises(kinonav.InputError, match="tiny_bad.map"):
        bad = tmp_path / "tiny_bad.map"
        bad.write_text("type octile\nheight 3\nwidth 4\nmap\n..\n")
        kinonav.load_map(str(bad))
