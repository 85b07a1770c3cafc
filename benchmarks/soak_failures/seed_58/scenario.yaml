# Soak world 58 (benchmarks/soak.py --seeds 58), kept because the run failed:
# t = 16.5 s: walker1 walked into the robot (robot at most 0.75 m/s over the 2 s before); 0 blocked plans in the 3 s before, first evasion attempt at t = 13.2 s; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_58/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 3.51, y: 2.21, yaw: -2.941}
goal: {x: 11.12, y: 6.59, yaw: -0.61}
world:
  add:
  - box:
      center: [1.08, 7.79]
      size: [1.15, 0.51]
      yaw: -1.127
  - box:
      center: [9.56, 7.51]
      size: [0.94, 0.71]
      yaw: -2.746
  - box:
      center: [1.86, 8.3]
      size: [0.52, 1.51]
      yaw: 1.431
  - box:
      center: [9.61, 5.55]
      size: [0.66, 0.43]
      yaw: -0.804
moving_obstacles:
- name: walker1
  disc: {radius: 0.31}
  waypoints:
  - [7.24, 1.27]
  - [10.68, 1.81]
  speed: 0.42
- name: walker2
  disc: {radius: 0.33}
  waypoints:
  - [6.4, 1.42]
  - [8.59, 1.94]
  speed: 0.46
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 58
