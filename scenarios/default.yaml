# The bundled demo: across the ~30 m polygon world (paper sec. V-B) with Kinodynamic A* + TEB,
# a box the map does not know about, and one person walking back and forth across the route at
# 0.4 m/s (blind: it does not avoid the robot). A robot that would have to stop in its way steps
# out of it instead (an evasion, see EvasionPlanner); same as scenarios/walker_meets_robot.yaml.
# Run: kinonav simulate   (or: kinonav simulate scenarios/default.yaml --out out/simulate)
map: ../maps/polygon_world_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 2.0, y: 2.0, yaw: 0.785}
goal: {x: 28.0, y: 28.0, yaw: 0.785}
world:
  add:
    - box: {center: [12.0, 12.5], size: [1.2, 1.2], yaw: 0.4}
moving_obstacles:
  - {name: walker, disc: {radius: 0.3}, waypoints: [[19.9, 24.1], [24.1, 19.9]], speed: 0.4}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
navigation: {local_rate: 10, command_rate: 50, replan_period: 0, deviation_tolerance: 0.5}
time_limit: 240
seed: 1
