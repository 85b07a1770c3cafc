# Closed-loop benchmark (benchmarks/closed_loop.yaml): 19 m through the north hall between the racks, a box and a walker crossing.
map: ../../../shared/maps/ros/warehouse.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: -7.0, y: 12.0, yaw: 0.0}
goal: {x: 12.0, y: 13.5, yaw: 0.0}
world:
  add:
    - box: {center: [4.0, 13.0], size: [1.0, 1.5], yaw: 0.0}
moving_obstacles:
  - {name: walker, disc: {radius: 0.3}, waypoints: [[1.5, 16.3], [1.5, 11.0]], speed: 0.35}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
