# Paper sec. V-C-3: moving obstacles the map cannot contain, seen only within lidar range; the
# costmap marks them from the latest scan and forgets them when they are no longer seen. Their
# tracks cross the route in open space (at least 0.64 m from the map's obstacles).
map: ../maps/polygon_world_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 2.0, y: 2.0, yaw: 0.0}
goal: {x: 17.0, y: 18.0, yaw: 0.785}
moving_obstacles:
  - {name: crossing, disc: {radius: 0.3}, waypoints: [[7.0, 5.0], [3.7, 6.2]], speed: 0.35}
  - {name: drifter, disc: {radius: 0.25}, waypoints: [[15.1, 13.6], [13.6, 16.8]], speed: 0.25}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 8.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 3
