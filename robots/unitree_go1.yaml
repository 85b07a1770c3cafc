# Unitree Go1. Velocity limits: the high-level walking mode limits of Unitree's legacy SDK
# (unitree_legged_sdk HighCmd: forward/backward speed within +-1 m/s in its default speed level,
# side speed +-0.6 m/s, yaw speed +-2 rad/s; the robot itself is rated faster in "sport" level).
# Footprint: Unitree's published standing size 645 mm x 280 mm, centred.
# Acceleration limits are not published: ASSUMPTION (1 m/s^2, 0.6 m/s^2, 1.5 rad/s^2).
# Commands below ~0.2 m/s may not move the robot (dead band, see docs/driver-protocol.md).
name: unitree_go1
max_vel_x: 1.0
max_vel_x_backwards: 1.0
max_vel_y: 0.6
max_vel_theta: 2.0
max_vel_trans: 1.0
acc_lim_x: 1.0
acc_lim_y: 0.6
acc_lim_theta: 1.5
footprint: [[0.3225, 0.14], [-0.3225, 0.14], [-0.3225, -0.14], [0.3225, -0.14]]
