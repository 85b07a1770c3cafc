# Soak world 111 (benchmarks/soak.py --seeds 111), kept because the run failed:
# t = 6.9 s: walker1 walked into the robot (robot at most 0.75 m/s over the 2 s before); 2 blocked plans in the 3 s before, first evasion attempt at t = 5.4 s; 1 collision(s) in the run
# Replay from the repository root: kinonav simulate benchmarks/soak_failures/seed_111/scenario.yaml
map: map.yaml
robot: ../../../robots/jueying_mini.yaml
start: {x: 3.69, y: 2.41, yaw: 1.431}
goal: {x: 9.53, y: 9.84, yaw: 0.873}
world:
  add:
  - box:
      center: [11.7, 5.45]
      size: [0.81, 1.47]
      yaw: 1.909
  - box:
      center: [12.48, 5.92]
      size: [0.76, 0.99]
      yaw: 1.259
  - box:
      center: [7.36, 7.47]
      size: [1.23, 0.93]
      yaw: 0.568
moving_obstacles:
- name: walker1
  disc: {radius: 0.27}
  waypoints:
  - [4.02, 5.36]
  - [6.05, 5.29]
  speed: 0.45
- name: walker2
  disc: {radius: 0.29}
  waypoints:
  - [11.53, 3.61]
  - [10.91, 1.53]
  speed: 0.34
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 111
