# Jueying Mini without lateral motion (max_vel_y 0): the "non-omnidirectional" model of the
# paper's Table III comparison. Every other value as in jueying_mini.yaml (Table I).
name: jueying_mini_diff
max_vel_x: 0.75
max_vel_x_backwards: 0.10
max_vel_y: 0.0
max_vel_theta: 0.70
max_vel_trans: 0.75
acc_lim_x: 1.00
acc_lim_y: 0.0
acc_lim_theta: 0.52
footprint: [[0.30, 0.20], [-0.30, 0.20], [-0.30, -0.20], [0.30, -0.20]]
