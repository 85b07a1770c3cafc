# Soak world 22 (benchmarks/soak.py --seeds 22): the robot crosses the lane of a blind walker
# (0.41 m/s) just as it turns back at its track's end (t = 6.6 s), which a constant-velocity
# prediction cannot foresee; the robot must keep out of the lane the walker has been seen walking.
# Replay: kinonav simulate scenarios/soak_walker_turning/scenario.yaml
map: map.yaml
robot: ../../robots/jueying_mini.yaml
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
