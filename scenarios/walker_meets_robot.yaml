# Regression case (was a known failure until 2026-12-12): the bundled demo with the walker at
# 0.4 m/s (blind: it does not avoid the robot). When it was written the walker met the robot at
# (22, 22) at t = 78 s: its predicted marks blocked the plan and the replan failed. The navigator
# used to stop the robot there, in the walker's lane, and the walker walked into it (1 collision at
# t = 80 s); now the robot evades (EvasionPlanner: a pose clear of the walker's predicted sweep,
# reached within its limits), waits and replans. When the robot reaches the track depends on every
# planner detail (since the soft-cost heuristic of Kinodynamic A* it crosses at t = 91 s, after the
# walker has passed), so the test ScenarioRunner.RobotStepsOutOfABlindWalkersLaneInsteadOfStoppingInIt
# times the encounter itself from this file's track and speed; RobotAtRestInABlindWalkersLaneStepsOutOfIt
# forces it (the robot at rest on the track, every plan failing). See benchmarks/results/navigation.md.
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
