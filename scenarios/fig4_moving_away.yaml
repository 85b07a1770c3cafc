# Paper Fig. 4: the robot is walking at 0.6 m/s away from the goal when the plan is made.
# Kinodynamic A* plans from that velocity (a smooth turn); a position-only planner ignores it.
map: ../maps/polygon_world_30m.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 20.0, y: 2.0, yaw: 0.0, vx: 0.6}
goal: {x: 8.0, y: 2.0, yaw: 3.1416}
planner: {name: kinodynamic_astar, time_limit: 1.0}
time_limit: 240
seed: 4
