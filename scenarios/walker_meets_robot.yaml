# Regression case (a known failure until 2026-12-12): the bundled demo with the walker at 0.4 m/s
# (blind: it does not avoid the robot). On main at 11:30 UTC it met the robot at (22, 22) at
# t = 78 s, its predicted marks blocked the plan, the replan failed and the navigator stopped the
# robot in the walker's lane: 1 collision at t = 80 s. With evasion (EvasionPlanner) the robot
# stepped out of the way, waited and replanned: 0 collisions. Since the Kinodynamic A* heuristic
# change (12:05) the robot meets the walker later and passes without stopping. Tests:
# ScenarioRunner.BlindWalkerScenarioEndsWithoutCollision, and the forced evasion next to it.
# See benchmarks/results/navigation.md.
# Run: kinonav simulate scenarios/walker_meets_robot.yaml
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
