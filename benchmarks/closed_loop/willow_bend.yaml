# Closed-loop benchmark (benchmarks/closed_loop.yaml): up willow's curved west corridor and right into the main corridor: about 23 m, a box in the corridor.
map: ../../../shared/maps/ros/willow-full-0.05.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: 19.0, y: 7.0, yaw: 1.5708}
goal: {x: 32.0, y: 17.5, yaw: 0.0}
world:
  add:
    - box: {center: [25.0, 17.1], size: [0.5, 0.5], yaw: 0.0}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
