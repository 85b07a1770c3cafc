# Closed-loop benchmark (benchmarks/closed_loop.yaml): up the aisle between the first two racks, then diagonally across the hall: about 25 m, two boxes in the aisle.
map: ../../../shared/maps/ros/warehouse.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: -5.5, y: -20.0, yaw: 1.5708}
goal: {x: 3.0, y: 3.0, yaw: 0.0}
world:
  add:
    - box: {center: [-5.0, -12.0], size: [1.2, 0.8], yaw: 0.0}
    - box: {center: [-5.9, -6.0], size: [0.6, 0.6], yaw: 0.0}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
