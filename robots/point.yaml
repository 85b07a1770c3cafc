# A zero-size robot for grid benchmarks (MovingAI scenario checks): no footprint, no inflation.
name: point
max_vel_x: 1.0
max_vel_x_backwards: 1.0
max_vel_y: 1.0
max_vel_theta: 1.0
max_vel_trans: 1.0
acc_lim_x: 1.0
acc_lim_y: 1.0
acc_lim_theta: 1.0
footprint_radius: 0.0
