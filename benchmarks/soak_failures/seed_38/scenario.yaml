# Soak world 38 (benchmarks/soak.py --seeds 38), kept because the run failed:
# t = 22.2 s: walker1 walked into the robot (robot at most 0.11 m/s over the 2 s before); 20 blocked plans in the 3 s before, first evasion attempt at t = 22.1 s; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_38/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 10.13, y: 9.81, yaw: -2.222}
goal: {x: 1.55, y: 3.44, yaw: -2.593}
world:
  add:
  - box:
      center: [7.81, 6.17]
      size: [0.99, 1.4]
      yaw: -1.46
  - box:
      center: [3.76, 4.85]
      size: [1.55, 1.3]
      yaw: 1.662
  - box:
      center: [1.3, 11.01]
      size: [1.31, 1.37]
      yaw: -1.001
  - box:
      center: [4.57, 1.64]
      size: [0.58, 0.47]
      yaw: 2.365
moving_obstacles:
- name: walker1
  disc: {radius: 0.34}
  waypoints:
  - [2.43, 8.77]
  - [4.63, 9.41]
  speed: 0.3
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 38
