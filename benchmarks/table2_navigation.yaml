# Paper Table II and Fig. 4 in closed loop: the same scenarios on the bundled ~30 m polygon world,
# the same TEB back end, the same hard constraint and robot; only the front end differs:
# Kinodynamic A* (plans from the robot's position and velocity) against traditional A*
# (grid_astar, 8-connected, then TimeParameterization from rest).
# Run: python3 benchmarks/table2_navigation.py [--build build] [--out out/table2]
planners:
  - {name: kinodynamic_astar, label: "Kinodynamic A*"}
  - {name: grid_astar, label: "Traditional A*"}
runs:
  - {group: "1", scenario: scenarios/table2_group1.yaml}
  - {group: "2", scenario: scenarios/table2_group2.yaml}
  - {group: "3", scenario: scenarios/table2_group3.yaml}
  - {group: "4", scenario: scenarios/table2_group4.yaml}
  - {group: "Fig. 4", scenario: scenarios/fig4_moving_away.yaml}
frame_period: 0      # no animation frames for benchmark runs (pictures are still drawn)
# Run with the scenario's own planners only (Kinodynamic A* + TEB): paper sec. V-C.
single_runs:
  - {group: "unknown obstacle", scenario: scenarios/unknown_obstacle.yaml}
  - {group: "moving obstacles", scenario: scenarios/moving_obstacles.yaml}
  - {group: "default (demo)", scenario: scenarios/default.yaml}
