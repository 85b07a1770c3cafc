# Closed-loop benchmark (benchmarks/closed_loop.yaml): from the south-east corner along the south wall below the pallets and up to the north-west: about 30 m, a box.
map: ../../../shared/maps/ros/depot.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: 27.5, y: 1.5, yaw: 3.1416}
goal: {x: 3.0, y: 12.0, yaw: 1.5708}
world:
  add:
    - box: {center: [9.0, 6.0], size: [1.5, 1.0], yaw: 0.0}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
