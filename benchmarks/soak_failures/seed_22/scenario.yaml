# Soak world 22 (benchmarks/soak.py --seeds 22), kept because the run failed:
# t = 8.5 s: walker1 walked into the robot (robot at most 0.74 m/s over the 2 s before); 1 blocked plans in the 3 s before, first evasion attempt at t = 7.4 s; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_22/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 12.75, y: 7.51, yaw: -1.777}
goal: {x: 2.62, y: 9.01, yaw: -2.633}
world:
  add:
  - box:
      center: [5.04, 9.41]
      size: [1.24, 1.13]
      yaw: 2.857
moving_obstacles:
- name: walker1
  disc: {radius: 0.28}
  waypoints:
  - [11.04, 6.6]
  - [9.82, 9.02]
  speed: 0.41
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 22
