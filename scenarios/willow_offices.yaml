# A closed-loop route on willow (../shared/maps/ros): from an office with chairs at (10.3, 8.4) along
# the corridors into the narrow passage north of (20.6, 18), 18 m apart in a straight line.
# The passage is narrower than the loop's default hard constraint allows ("circumscribed": the
# centre 0.445 m from every obstacle cell for the 0.6 m x 0.4 m Jueying): with it the global
# planner reports the goal unreachable, while `kinonav plan` (the inscribed constraint, 0.2 m)
# finds the route. Here the inscribed constraint is chosen; the TEB turns the footprint through.
map: ../../shared/maps/ros/willow-full-0.05.yaml
robot: ../robots/jueying_mini.yaml
start: {x: 10.28, y: 8.43, yaw: 1.5708}
goal: {x: 20.58, y: 23.28, yaw: 1.5708}
planner: {name: kinodynamic_astar, time_limit: 1.0, hard_constraint: inscribed}
lidar: {range_max: 10.0, fov_deg: 360, beams: 360, noise_std: 0.01}
time_limit: 240
seed: 1
