# Scale-out check (CTest bench_parallel_shards): the same experiment whole and as four shards run
# by GNU parallel must give the same database row for row, apart from times. The planners here
# are deterministic (Kinodynamic A*, grid A*); a sampling planner's rows depend on how many
# iterations fit in its time limit, so they would differ between any two runs.
name: parallel_shards
description: Four random queries on the bundled 20 m polygon world, two deterministic planners.
robot: ../../robots/jueying_mini.yaml
maps:
  - file: ../../maps/polygon_world_20m.yaml
queries:
  - random: {count: 4, seed: 5, min_distance: 4, max_distance: 12, min_clearance: 0.5}
planners:
  - planner: kinodynamic_astar
  - planner: grid_astar
runs: 2
time_limit: 5.0
seed: 1
