#pragma once
/// \file
/// Parameters of the Timed Elastic Band post-optimizer. Names follow teb_local_planner where it has
/// the concept; the weights gamma_k of eq. 24 are the weight_* fields (cost = weight * error^2).

#include <string>
#include <vector>

namespace kinonav {

/// Kinematic model of the band.
enum class TebModel {
  Auto,  ///< omni when the robot has max_vel_y > 0, else diff
  Omni,  ///< omnidirectional (paper sec. IV): separate forward/backward/lateral/yaw limits, free heading
  Diff,  ///< diff-drive comparison: vy = 0 by the original TEB kinematic constraint, forward preferred
};

/// How the band's headings are initialised.
enum class TebHeadingInit {
  Auto,   ///< per leg, the fastest of: the input's headings, holding the heading (side-step), facing the motion
  Input,  ///< the input's yaw as given
};

/// Which Levenberg-Marquardt solves the band's rounds.
enum class TebSolver {
  Band,   ///< BandSolver: the normal equations in band form, a banded Cholesky (default)
  Ceres,  ///< ceres::Solve with linear_solver (the same semantics; for comparison)
};

/// Linear solver inside each Levenberg-Marquardt step of the Ceres solver.
enum class TebLinearSolver { SparseNormalCholesky, DenseSchur, DenseQr };

struct TebConfig {
  TebModel model = TebModel::Auto;
  TebHeadingInit heading_init = TebHeadingInit::Auto;

  // Band discretisation (autoResize around dt_ref with hysteresis).
  double dt_ref = 0.3;         ///< desired time between poses [s]
  double dt_hysteresis = 0.1;  ///< split above dt_ref + h, merge below dt_ref - h [s]
  double dt_min = 0.01;        ///< shortest interval of the initial timing [s] (the optimizer keeps dT > 0)
  int min_samples = 3;         ///< fewest poses of the band
  int max_samples = 1000;      ///< most poses of the band

  // Solver.
  int no_outer_iterations = 4;  ///< resize + rebuild + solve rounds
  int no_inner_iterations = 5;  ///< Levenberg-Marquardt iterations per round
  /// Levenberg-Marquardt's trust-region radius (1 / its initial damping) at the start of each round
  /// but the last; a large one (1e8) takes nearly Gauss-Newton steps.
  double initial_trust_region = 1e8;
  /// The radius at the start of the last regular round and of the repair rounds: damped steps that
  /// settle the soft constraints the undamped rounds overshoot.
  double final_trust_region = 10.0;
  /// Extra rounds, each with the obstacle weight raised by weight_adapt_factor again, while the
  /// final check still finds the footprint overlapping an obstacle (0: report the overlap only).
  int no_collision_repair_rounds = 3;
  double time_budget = 0.1;     ///< hard stop on the whole optimisation [s]; <= 0 for none
  TebSolver solver = TebSolver::Band;
  TebLinearSolver linear_solver = TebLinearSolver::SparseNormalCholesky;  ///< solver: ceres only

  // Limits.
  double penalty_epsilon = 0.01;  ///< hinge margin inside every limit (clamped, never inverted)

  // Obstacles.
  double min_obstacle_dist = 0.1;     ///< footprint clearance the strong obstacle hinge keeps [m]
  double inflation_dist = 0.3;        ///< clearance below which the weak inflation hinge acts [m]
  double obstacle_search_dist = 0.5;  ///< circles within inflation_dist + this get a residual [m]
  int footprint_circles = 0;          ///< circles covering the footprint; 0 = chosen from the polygon

  // Weights gamma_k (eq. 24).
  double weight_max_vel_x = 1000.0;
  double weight_max_vel_y = 1000.0;
  double weight_max_vel_theta = 1000.0;
  double weight_max_vel_trans = 1000.0;
  double weight_acc_lim_x = 1000.0;
  double weight_acc_lim_y = 1000.0;
  double weight_acc_lim_theta = 1000.0;
  double weight_optimaltime = 1.0;       ///< minimum time: weight * sum dT
  double weight_obstacle = 1000.0;       ///< below min_obstacle_dist; grows by weight_adapt_factor per round
  double weight_inflation = 1.0;         ///< below inflation_dist
  double weight_adapt_factor = 3.0;      ///< obstacle weight growth per outer iteration
  double weight_global_path = 0.2;       ///< attraction to the initial path
  double weight_yaw_change = 0.1;        ///< energy: integral of omega^2 dt (paper sec. IV)
  double weight_forward_motion = 0.05;   ///< gamma_x of the integral of vx^2 dt
  double weight_lateral_motion = 1.0;    ///< gamma_y of the integral of vy^2 dt (> gamma_x: prefer forward)
  double weight_kinematics_nh = 1e6;     ///< diff model only: non-holonomic constraint (soft: 1e3 lets it slip ~5 %)
  double weight_kinematics_forward_drive = 10.0;  ///< diff model only: forward-drive preference

  // Warm start: keep the previous band unless the goal moved more than this.
  double force_reinit_new_goal_dist = 1.0;     ///< [m]
  double force_reinit_new_goal_angular = 1.57; ///< [rad]

  /// Sets a parameter from text ("dt_ref", "0.25"); \p source names where it came from in errors.
  void set(const std::string& name, const std::string& value, const std::string& source = "teb parameter");
  /// Every parameter name accepted by set().
  static std::vector<std::string> parameterNames();
  /// Reads a YAML mapping of parameters (unknown keys are errors).
  static TebConfig fromYaml(const std::string& path);
  /// Throws InputError naming \p source and the field for any value out of range.
  void validate(const std::string& source = "teb config") const;
};

const char* toString(TebModel model);

}  // namespace kinonav
