# Kinodynamic A* against OMPL's kinodynamic planners (SST, RRT, KPIECE) on the same 4-D double
# integrator problem, and against geometric RRT* (and grid A*) in the plane followed by time
# parameterisation, on three real maps. Every planner gets the same time budget (5 s); SST is
# also run with 20 s and 60 s (and RRT* with 0.5 s) to measure how long it needs to reach a cost
# comparable to Kinodynamic A*'s (report section "Time to a comparable cost").
#
# The maps live beside the project in ../shared/maps (not copied into it). Their paths below are
# relative to the repository root: a relative path is looked up beside this file first, then in the
# current directory, so run from the repository root:
#   kinonav bench benchmarks/planners.yaml --out benchmark-results/planners
name: planners
description: >-
  Kinodynamic A* vs OMPL's SST, RRT and KPIECE (control planners on the same double integrator, propagator,
  objective and validity checker) and RRT* / grid A* (plane, timed afterwards) on willow-full-0.05, depot and
  warehouse, two seeded random reachable start/goal pairs (10-30 m apart) per map.
robot: ../robots/jueying_mini.yaml
maps:
  - {name: willow, file: ../shared/maps/ros/willow-full-0.05.yaml}
  - {name: depot, file: ../shared/maps/ros/depot.yaml}
  - {name: warehouse, file: ../shared/maps/ros/warehouse.yaml}
problem:
  rho: 1.0
  rho_c: 1.0
  # Sampling-based control planners practically never hit 0.1 m / 0.1 m/s; 0.25 / 0.25 gives them a chance.
  goal_tolerance: 0.25
  goal_velocity_tolerance: 0.25
queries:
  - {map: willow, random: {count: 2, seed: 1, min_distance: 10, max_distance: 30, min_clearance: 0.5}}
  - {map: depot, random: {count: 2, seed: 1, min_distance: 10, max_distance: 30, min_clearance: 0.5}}
  - {map: warehouse, random: {count: 2, seed: 1, min_distance: 10, max_distance: 30, min_clearance: 0.5}}
planners:
  - {planner: kinodynamic_astar, runs: 5}
  # Anytime: a first solution at lambda 6, then lambda 1.4 lowered to 1 while the budget lasts, with a corridor round at lambda 1.75
  # within 1.5 m of each new incumbent (anytime_corridor_radius, anytime_corridor_lambda; benchmarks/anytime.yaml is the small run of it).
  - {planner: kinodynamic_astar, name: kinodynamic_astar_anytime_0.1s, params: {anytime: 1, max_expansions: 500000}, time_limit: 0.1}
  - {planner: kinodynamic_astar, name: kinodynamic_astar_anytime_1s, params: {anytime: 1, max_expansions: 500000}, time_limit: 1}
  - {planner: kinodynamic_astar, name: kinodynamic_astar_anytime_5s, params: {anytime: 1, max_expansions: 500000}}
  - {planner: sst, name: sst_5s}
  - {planner: rrt, name: rrt_5s}
  - {planner: kpiece, name: kpiece_5s}
  - {planner: rrtstar, name: rrtstar_5s}
  - {planner: grid_astar}
  - {planner: sst, name: sst_20s, time_limit: 20, runs: 2}
  - {planner: sst, name: sst_60s, time_limit: 60, runs: 1}
  - {planner: rrtstar, name: rrtstar_0.5s, time_limit: 0.5}
  # The cost-over-time comparison at 0.1, 1 and 5 s (report: "Cost at 0.1, 1 and 5 s").
  - {planner: sst, name: sst_0.1s, time_limit: 0.1}
  - {planner: sst, name: sst_1s, time_limit: 1}
  - {planner: rrtstar, name: rrtstar_0.1s, time_limit: 0.1}
  - {planner: rrtstar, name: rrtstar_1s, time_limit: 1}
runs: 3
time_limit: 5
seed: 1
report:
  reference: kinodynamic_astar
  comparable_cost_tolerance: 0.1
