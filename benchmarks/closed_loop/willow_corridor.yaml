# Closed-loop benchmark (benchmarks/closed_loop.yaml): 20.5 m along willow's 2 m main corridor, two boxes on alternate walls (a slalom).
map: ../../../shared/maps/ros/willow-full-0.05.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: 13.5, y: 17.5, yaw: 0.0}
goal: {x: 34.0, y: 17.5, yaw: 0.0}
world:
  add:
    - box: {center: [20.0, 17.15], size: [0.5, 0.5], yaw: 0.0}
    - box: {center: [28.0, 17.85], size: [0.6, 0.5], yaw: 0.0}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
