# Soak world 78 (benchmarks/soak.py --seeds 78), kept because the run failed:
# t = 25.3 s: walker1 walked into the robot (robot at most 0.15 m/s over the 2 s before); 16 blocked plans in the 3 s before, no evasion attempted before; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_78/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 9.71, y: 2.68, yaw: 1.598}
goal: {x: 1.96, y: 6.78, yaw: 1.516}
world:
  add:
  - box:
      center: [8.41, 7.31]
      size: [1.27, 0.82]
      yaw: -1.974
  - box:
      center: [4.5, 4.9]
      size: [0.63, 0.96]
      yaw: 2.154
moving_obstacles:
- name: walker1
  disc: {radius: 0.26}
  waypoints:
  - [1.3, 4.81]
  - [3.64, 1.39]
  speed: 0.39
- name: walker2
  disc: {radius: 0.26}
  waypoints:
  - [11.7, 1.29]
  - [11.64, 4.56]
  speed: 0.4
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 78
