# The first solve of a planner instance against its later ones: Kinodynamic A* one-shot and anytime
# 0.1 s, 6 runs each, on planners.yaml's two willow queries (the same problem). OMPL's benchmark sets
# each planner up once and then solves it 6 times (clear() between runs): a run that differs from
# the others only by being the first shows what the first solve pays that later ones reuse
# (benchmarks/results/kinodynamic_astar.md, "The first solve of a planner instance"). The runs'
# expansions are in the database's runs table. Run from the repository root:
#   kinonav bench benchmarks/first_solve.yaml --out benchmark-results/first_solve
name: first_solve
description: >-
  Kinodynamic A* one-shot and anytime 0.1 s on willow-full-0.05, planners.yaml's two seeded random
  reachable start/goal pairs (10-30 m apart), 6 runs per planner instance.
robot: ../robots/jueying_mini.yaml
maps:
  - {name: willow, file: ../shared/maps/ros/willow-full-0.05.yaml}
problem:
  rho: 1.0
  rho_c: 1.0
  goal_tolerance: 0.25
  goal_velocity_tolerance: 0.25
queries:
  - {map: willow, random: {count: 2, seed: 1, min_distance: 10, max_distance: 30, min_clearance: 0.5}}
planners:
  - {planner: kinodynamic_astar}
  - {planner: kinodynamic_astar, name: kinodynamic_astar_anytime_0.1s, params: {anytime: 1, max_expansions: 500000}, time_limit: 0.1}
runs: 6
time_limit: 5
seed: 1
