# Paper Table II, group 4: the same start and goal for Kinodynamic A* + TEB and for traditional
# A* (grid_astar + TimeParameterization) + TEB (--planner grid_astar); the map is fully known.
map: ../maps/polygon_world_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 28.0, y: 28.0, yaw: 3.1416}
goal: {x: 12.0, y: 24.0, yaw: 3.1416}
planner: {name: kinodynamic_astar, time_limit: 2.0}
time_limit: 240
seed: 4
