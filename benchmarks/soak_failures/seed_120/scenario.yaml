# Soak world 120 (benchmarks/soak.py --seeds 120), kept because the run failed:
# t = 54.8 s: walker1 walked into the robot (robot at most 0.14 m/s over the 2 s before); 14 blocked plans in the 3 s before, no evasion attempted before; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_120/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 1.73, y: 3.15, yaw: 2.661}
goal: {x: 8.6, y: 8.17, yaw: -1.067}
world:
  add:
  - box:
      center: [4.71, 0.87]
      size: [0.67, 1.38]
      yaw: -1.382
  - box:
      center: [5.11, 5.48]
      size: [1.1, 1.17]
      yaw: -1.19
  - box:
      center: [6.21, 8.52]
      size: [0.4, 1.05]
      yaw: 2.029
moving_obstacles:
- name: walker1
  disc: {radius: 0.25}
  waypoints:
  - [4.83, 9.47]
  - [2.55, 9.27]
  speed: 0.36
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 120
