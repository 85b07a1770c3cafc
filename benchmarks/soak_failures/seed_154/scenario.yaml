# Soak world 154 (benchmarks/soak.py --seeds 154), kept because the run failed:
# t = 78.9 s: walker1 walked into the robot (robot at most 0.13 m/s over the 2 s before); 21 blocked plans in the 3 s before, first evasion attempt at t = 78.1 s; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_154/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 8.27, y: 11.31, yaw: -0.561}
goal: {x: 1.14, y: 2.77, yaw: -3.008}
world:
  add:
  - box:
      center: [5.94, 8.29]
      size: [0.84, 1.59]
      yaw: 2.798
  - box:
      center: [5.28, 1.0]
      size: [0.68, 1.29]
      yaw: 2.433
  - box:
      center: [1.74, 11.59]
      size: [0.82, 0.7]
      yaw: 0.119
moving_obstacles:
- name: walker1
  disc: {radius: 0.33}
  waypoints:
  - [3.16, 8.92]
  - [1.8, 7.37]
  speed: 0.26
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 154
