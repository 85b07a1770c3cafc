# Soak world 50 (benchmarks/soak.py --seeds 50), kept because the run failed:
# t = 11.1 s: walker1 walked into the robot (robot at most 0.28 m/s over the 2 s before); 12 blocked plans in the 3 s before, first evasion attempt at t = 11.3 s; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_50/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 9.9, y: 8.81, yaw: -0.647}
goal: {x: 2.73, y: 2.95, yaw: 2.706}
world:
  add:
  - box:
      center: [5.43, 6.02]
      size: [0.95, 0.72]
      yaw: 1.231
  - box:
      center: [1.5, 6.33]
      size: [1.47, 1.38]
      yaw: 0.104
  - box:
      center: [1.18, 1.52]
      size: [1.36, 0.67]
      yaw: -0.779
  - box:
      center: [5.58, 4.64]
      size: [0.68, 1.51]
      yaw: 2.017
moving_obstacles:
- name: walker1
  disc: {radius: 0.32}
  waypoints:
  - [6.59, 9.09]
  - [10.66, 5.88]
  speed: 0.4
- name: walker2
  disc: {radius: 0.26}
  waypoints:
  - [9.7, 6.79]
  - [6.46, 9.08]
  speed: 0.37
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 50
