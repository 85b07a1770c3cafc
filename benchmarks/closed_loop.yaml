# Closed-loop benchmark on the real maps of ../shared/maps/ros (issue 13): routes of 19-30 m with
# boxes the map does not know (`world: add:`) and, in four of them, a walker crossing or coming the
# other way (`moving_obstacles`). Every scenario uses the robot file robots/jueying_mini.yaml, the
# bundled planners (Kinodynamic A* + TEB) and a 360-beam lidar of 10 m.
# Run from the repository root:  make bench-closed-loop
#   (= /usr/bin/python3 benchmarks/closed_loop.py --build build; writes benchmarks/results/closed_loop.md)
description: >-
  Ten closed-loop scenarios on warehouse.yaml (0.03 m cells), willow-full-0.05.yaml and depot.yaml
  (0.05 m cells) of ../shared/maps/ros, robot robots/jueying_mini.yaml (0.60 m x 0.40 m footprint,
  max_vel_x 0.75 m/s, acc_lim_x 1 m/s^2), scenarios in benchmarks/closed_loop/.
frame_period: 0      # no animation frames (run.png is still drawn)
scenarios:
  - {name: warehouse_aisle, scenario: benchmarks/closed_loop/warehouse_aisle.yaml}
  - {name: warehouse_hall_walker, scenario: benchmarks/closed_loop/warehouse_hall_walker.yaml}
  - {name: warehouse_racks, scenario: benchmarks/closed_loop/warehouse_racks.yaml}
  - {name: warehouse_north_walker, scenario: benchmarks/closed_loop/warehouse_north_walker.yaml}
  - {name: willow_corridor, scenario: benchmarks/closed_loop/willow_corridor.yaml}
  - {name: willow_corridor_walker, scenario: benchmarks/closed_loop/willow_corridor_walker.yaml}
  - {name: willow_bend, scenario: benchmarks/closed_loop/willow_bend.yaml}
  - {name: depot_diagonal, scenario: benchmarks/closed_loop/depot_diagonal.yaml}
  - {name: depot_walker, scenario: benchmarks/closed_loop/depot_walker.yaml}
  - {name: depot_return, scenario: benchmarks/closed_loop/depot_return.yaml}
