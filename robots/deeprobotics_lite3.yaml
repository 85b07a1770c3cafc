# DeepRobotics Lite3. Velocity limits: the vendor's motion-host manual as reported in the driver
# notes (vx +-1 m/s, vy +-0.5 m/s, yaw rate +-1.5 rad/s over the UDP interface).
# Footprint: the vendor's published standing size 610 mm x 370 mm (length x width), centred.
# Acceleration limits are not published: ASSUMPTION, chosen conservatively (1 m/s^2, 0.5 m/s^2, 1 rad/s^2).
name: deeprobotics_lite3
max_vel_x: 1.0
max_vel_x_backwards: 1.0
max_vel_y: 0.5
max_vel_theta: 1.5
max_vel_trans: 1.0
acc_lim_x: 1.0
acc_lim_y: 0.5
acc_lim_theta: 1.0
footprint: [[0.305, 0.185], [-0.305, 0.185], [-0.305, -0.185], [0.305, -0.185]]
driver:
  sign: {vx: 1, vy: 1, wz: 1}
