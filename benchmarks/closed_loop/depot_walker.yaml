# Closed-loop benchmark (benchmarks/closed_loop.yaml): 23 m west to east, a box on the straight line and a walker crossing the open floor.
map: ../../../shared/maps/ros/depot.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: 2.0, y: 8.0, yaw: 0.0}
goal: {x: 24.5, y: 9.3, yaw: 0.0}
world:
  add:
    - box: {center: [8.0, 8.0], size: [0.8, 0.8], yaw: 0.0}
moving_obstacles:
  - {name: walker, disc: {radius: 0.3}, waypoints: [[11.0, 2.0], [11.0, 13.5]], speed: 0.4}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
