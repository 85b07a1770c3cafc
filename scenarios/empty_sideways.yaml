# Issue 13's sideways case: on an empty 30 m map the goal lies 22 m to the robot's right, and the
# robot starts and ends facing +y. Walking sideways (0.20 m/s) would take 110 s; turning to face
# the goal, walking forward and turning back takes about 35 s. The closed loop should take no
# longer than its own first global plan promises (x 1.2, tests/navigation/ClosedLoopSpeedTest).
map: ../maps/empty_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 26.0, y: 15.0, yaw: 1.5708}
goal: {x: 4.0, y: 15.0, yaw: 1.5708}
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
