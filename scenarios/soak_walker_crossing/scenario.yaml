# Soak world 39 (benchmarks/soak.py --seeds 39): a blind walker (0.36 m/s) crosses the route while
# each replan is blocked again by its predicted marks. Stopping or creeping back there got the robot
# hit; the navigator must step out of the lane early. Replay: kinonav simulate scenarios/soak_walker_crossing/scenario.yaml
map: map.yaml
robot: ../../robots/jueying_mini.yaml
start: {x: 4.09, y: 1.46, yaw: 0.348}
goal: {x: 8.84, y: 10.26, yaw: -2.704}
world:
  add:
  - box:
      center: [7.78, 6.68]
      size: [0.54, 0.93]
      yaw: 3.047
  - box:
      center: [5.28, 10.19]
      size: [0.69, 1.05]
      yaw: 2.561
moving_obstacles:
- name: walker1
  disc: {radius: 0.28}
  waypoints:
  - [5.97, 1.6]
  - [8.78, 2.23]
  speed: 0.36
- name: walker2
  disc: {radius: 0.29}
  waypoints:
  - [8.8, 1.74]
  - [9.49, 4.53]
  speed: 0.25
planner: {name: kinodynamic_astar, time_limit: 1.0}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 300
seed: 39
