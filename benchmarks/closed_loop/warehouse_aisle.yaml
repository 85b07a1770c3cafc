# Closed-loop benchmark (benchmarks/closed_loop.yaml): 23 m up the west aisle of the warehouse between the wall and the first rack, two boxes on alternate sides.
map: ../../../shared/maps/ros/warehouse.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: -12.5, y: -21.0, yaw: 1.5708}
goal: {x: -12.5, y: 2.0, yaw: 1.5708}
world:
  add:
    - box: {center: [-12.9, -14.0], size: [1.0, 1.0], yaw: 0.0}
    - box: {center: [-12.0, -6.0], size: [0.8, 0.8], yaw: 0.3}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
