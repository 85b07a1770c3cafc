# Closed-loop benchmark (benchmarks/closed_loop.yaml): 23 m back along the main corridor, a box and a walker coming the other way along the corridor.
map: ../../../shared/maps/ros/willow-full-0.05.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: 37.0, y: 17.5, yaw: 3.1416}
goal: {x: 14.0, y: 17.5, yaw: 3.1416}
world:
  add:
    - box: {center: [30.0, 17.2], size: [0.5, 0.5], yaw: 0.0}
moving_obstacles:
  - {name: walker, disc: {radius: 0.25}, waypoints: [[20.0, 17.9], [27.0, 17.9]], speed: 0.4}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
