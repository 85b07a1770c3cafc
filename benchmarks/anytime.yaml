# Cost over time: anytime Kinodynamic A* (a first solution at lambda 6, then lambda 1.4 lowered to 1 while the budget lasts, with
# a corridor round at lambda 1.75 within 1.5 m of each new incumbent: anytime_corridor_radius, anytime_corridor_lambda) against
# OMPL's SST and geometric RRT* (then timed) and grid A* (then timed), each with 0.1, 1 and 5 s, on
# one seeded random query per real map. The same queries and problem as planners.yaml (which also
# lists the anytime planner); this file is the small run that benchmarks/results/planners.md reports
# in "Anytime: cost at 0.1, 1 and 5 s". Run from the repository root:
#   kinonav bench benchmarks/anytime.yaml --out benchmark-results/anytime
name: anytime
description: >-
  Anytime Kinodynamic A* vs SST, RRT* + timing and grid A* + timing at 0.1, 1 and 5 s on willow-full-0.05,
  depot and warehouse, one seeded random reachable start/goal pair (10-30 m apart) per map.
robot: ../robots/jueying_mini.yaml
maps:
  - {name: willow, file: ../shared/maps/ros/willow-full-0.05.yaml}
  - {name: depot, file: ../shared/maps/ros/depot.yaml}
  - {name: warehouse, file: ../shared/maps/ros/warehouse.yaml}
problem:
  rho: 1.0
  rho_c: 1.0
  goal_tolerance: 0.25
  goal_velocity_tolerance: 0.25
queries:
  - {map: willow, random: {count: 1, seed: 1, min_distance: 10, max_distance: 30, min_clearance: 0.5}}
  - {map: depot, random: {count: 1, seed: 1, min_distance: 10, max_distance: 30, min_clearance: 0.5}}
  - {map: warehouse, random: {count: 1, seed: 1, min_distance: 10, max_distance: 30, min_clearance: 0.5}}
planners:
  - {planner: kinodynamic_astar, name: ka_oneshot}
  - {planner: kinodynamic_astar, name: ka_anytime_0.1s, params: {anytime: 1, max_expansions: 500000}, time_limit: 0.1}
  - {planner: kinodynamic_astar, name: ka_anytime_1s, params: {anytime: 1, max_expansions: 500000}, time_limit: 1}
  - {planner: kinodynamic_astar, name: ka_anytime_5s, params: {anytime: 1, max_expansions: 500000}, time_limit: 5}
  - {planner: sst, name: sst_0.1s, time_limit: 0.1}
  - {planner: sst, name: sst_1s, time_limit: 1}
  - {planner: sst, name: sst_5s, time_limit: 5}
  - {planner: rrtstar, name: rrtstar_0.1s, time_limit: 0.1}
  - {planner: rrtstar, name: rrtstar_1s, time_limit: 1}
  - {planner: rrtstar, name: rrtstar_5s, time_limit: 5}
  - {planner: grid_astar}
runs: 2
time_limit: 5
seed: 1
report:
  reference: ka_anytime_5s
  comparable_cost_tolerance: 0.03
