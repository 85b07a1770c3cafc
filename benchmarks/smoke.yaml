# Smoke benchmark: small and fast (the CTest test 'bench_smoke' runs it), every code path once:
# a control and a geometric planner group, explicit and random queries, custom run properties.
name: smoke
description: Smoke test of the benchmark harness on the bundled 20 m polygon world.
robot: ../robots/jueying_mini.yaml
maps:
  - file: ../maps/polygon_world_20m.yaml
queries:
  - start: [2.0, 2.0]
    goal: [8.0, 6.0]
  - random: {count: 1, seed: 3, min_distance: 5, max_distance: 10, min_clearance: 0.5}
planners:
  - planner: kinodynamic_astar
  - planner: grid_astar
  - planner: sst
    time_limit: 1.0
  - planner: rrtstar
    time_limit: 0.5
runs: 2
time_limit: 5.0
seed: 1
report:
  reference: kinodynamic_astar
