# Paper Table III / Fig. 7: three parallel via points; at each the robot faces the object (+y)
# and stays 2 s. The omnidirectional model side-steps between them; compare with
# --robot robots/jueying_mini_diff.yaml (the non-omnidirectional model).
map: ../maps/polygon_world_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 8.0, y: 2.0, yaw: 0.0}
via_points:
  - {x: 12.0, y: 2.0, yaw: 1.5708, dwell: 2.0}
  - {x: 14.5, y: 2.0, yaw: 1.5708, dwell: 2.0}
  - {x: 17.0, y: 2.0, yaw: 1.5708, dwell: 2.0}
planner: {name: kinodynamic_astar, time_limit: 1.0}
time_limit: 240
seed: 5
