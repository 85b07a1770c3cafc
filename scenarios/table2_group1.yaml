# Paper Table II, group 1: the same start and goal for Kinodynamic A* + TEB and for traditional
# A* (grid_astar + TimeParameterization) + TEB (--planner grid_astar); the map is fully known.
map: ../maps/polygon_world_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 2.0, y: 2.0, yaw: 0.785}
goal: {x: 17.0, y: 18.0, yaw: 0.785}
planner: {name: kinodynamic_astar, time_limit: 2.0}
time_limit: 240
seed: 1
