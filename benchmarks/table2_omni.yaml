# Table II with the robot-frame limits for both planners (the omni comparison): Kinodynamic A* plans
# with its planner parameter model = omni, and the A* path is timed under the same robot-frame limits
# (forward <= max_vel_x, tangential <= acc_lim_x, centripetal <= acc_lim_y, yaw rate <= max_vel_theta,
# heading along the path). The runner gives the omni planner the omni control problem (start and goal
# yaw of each query, at rest). Its "valid" column checks the isotropic model's world-axis
# acceleration bound (acc_lim_x per axis), which the omni plans' centripetal accelerations exceed;
# their robot-frame limits are checked by PlanLimitsTest. Otherwise as benchmarks/table2.yaml:
# Paper Table II (§V.B.1): Kinodynamic A* against traditional A* (8-connected grid A* whose path is
# then time-parameterised under the robot's limits) on the bundled 30 m x 30 m polygon world, four
# start/goal groups. The groups are the ones of scenarios/table2_group{1..4}.yaml, so that these
# open-loop plans and the closed-loop runs of `kinonav simulate` use the same queries.
# Run from the repository root:  kinonav bench benchmarks/table2_omni.yaml --out benchmark-results/table2_omni
name: table2_omni
description: >-
  Paper Table II, robot-frame (omni) limits for both: Kinodynamic A* (model omni) vs traditional A* (grid_astar + time parameterisation) on the 30 m x 30 m
  polygon world (maps/polygon_world_30m.yaml), the four start/goal groups of scenarios/table2_group*.yaml,
  robot robots/jueying_mini.yaml. Both planners are deterministic; the runs repeat them for timing.
robot: ../robots/jueying_mini.yaml
maps:
  - file: ../maps/polygon_world_30m.yaml
problem:
  rho: 1.0        # time weight of eq. 5
  rho_c: 1.0      # soft collision weight of eq. 13
  time_parameterization: {model: omni}
queries:
  - {start: [2.0, 2.0, 0.785], goal: [17.0, 18.0, 0.785]}     # group 1
  - {start: [22.0, 2.0, 3.1416], goal: [12.0, 6.0, 3.1416]}   # group 2
  - {start: [2.0, 27.0, 0.0], goal: [15.0, 17.0, 0.0]}        # group 3
  - {start: [28.0, 28.0, 3.1416], goal: [12.0, 24.0, 3.1416]} # group 4
planners:
  - planner: kinodynamic_astar
    params: {model: omni}
  - planner: grid_astar
    name: traditional_astar
runs: 10
time_limit: 10
seed: 1
report:
  reference: kinodynamic_astar
