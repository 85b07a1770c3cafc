# DeepRobotics Jueying Mini, as in Table I of the paper (Wang et al., "Search-based Kinodynamic
# Motion Planning for Omnidirectional Quadruped Robots").
# The footprint is an ASSUMPTION: the paper gives no dimensions; 0.60 m x 0.40 m, centred on the body.
name: jueying_mini
max_vel_x: 0.75            # v_x max [m/s]
max_vel_x_backwards: 0.10  # v_x min (magnitude) [m/s]
max_vel_y: 0.20            # v_y max [m/s]
max_vel_theta: 0.70        # omega max [rad/s]
max_vel_trans: 0.75        # total planar speed: the forward limit (avoids sqrt(2) diagonals)
acc_lim_x: 1.00            # a_x max [m/s^2]
acc_lim_y: 0.17            # a_y max [m/s^2]
acc_lim_theta: 0.52        # alpha max [rad/s^2]
footprint: [[0.30, 0.20], [-0.30, 0.20], [-0.30, -0.20], [0.30, -0.20]]
driver:
  sign: {vx: 1, vy: 1, wz: 1}
