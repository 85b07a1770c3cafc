# Closed-loop benchmark (benchmarks/closed_loop.yaml): 24 m across the warehouse's central hall, a box on the straight line and a walker crossing the route.
map: ../../../shared/maps/ros/warehouse.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: -12.0, y: 2.5, yaw: 0.0}
goal: {x: 12.0, y: 2.5, yaw: 0.0}
world:
  add:
    - box: {center: [-2.0, 2.6], size: [1.0, 1.0], yaw: 0.0}
moving_obstacles:
  - {name: walker, disc: {radius: 0.3}, waypoints: [[5.0, 5.2], [5.0, 0.6]], speed: 0.4}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
