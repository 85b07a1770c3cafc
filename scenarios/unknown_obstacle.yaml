# Paper sec. V-C-1: an incompletely known environment. A wall the map does not show closes the
# direct route; the lidar reveals it, the remaining plan becomes blocked in the costmap and the
# global planner replans around it from the robot's current (moving) state.
map: ../maps/polygon_world_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 2.0, y: 2.0, yaw: 0.0}
goal: {x: 12.0, y: 6.0, yaw: 0.0}
world:
  add:
    - box: {center: [7.5, 2.85], size: [0.4, 5.3], yaw: 0.0}   # from the border wall up to y = 5.5
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 2
