# Soak world 87 (benchmarks/soak.py --seeds 87), kept because the run failed:
# t = 47.3 s: walker1 walked into the robot (robot at most 0.12 m/s over the 2 s before); 15 blocked plans in the 3 s before, no evasion attempted before; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_87/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 2.61, y: 1.24, yaw: -1.924}
goal: {x: 6.87, y: 8.61, yaw: 1.95}
world:
  add:
  - box:
      center: [8.11, 10.34]
      size: [1.53, 1.01]
      yaw: 0.152
  - box:
      center: [1.1, 7.38]
      size: [1.55, 1.37]
      yaw: -1.568
moving_obstacles:
- name: walker1
  disc: {radius: 0.33}
  waypoints:
  - [4.19, 2.6]
  - [2.53, 3.25]
  speed: 0.22
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 87
