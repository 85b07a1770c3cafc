# Closed-loop benchmark (benchmarks/closed_loop.yaml): 27 m across the depot from the south-west corner to the east between the pallet rows, two boxes.
map: ../../../shared/maps/ros/depot.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: 2.0, y: 2.0, yaw: 0.3}
goal: {x: 27.5, y: 9.2, yaw: 0.0}
world:
  add:
    - box: {center: [7.0, 3.5], size: [1.0, 1.0], yaw: 0.0}
    - box: {center: [12.0, 8.5], size: [1.0, 1.2], yaw: 0.5}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
