#pragma once
/// \file
/// What a TEB run produced and how it stands against the robot: per-limit peaks and excesses,
/// footprint clearance, cost, iterations and time. Violations are reported, never hidden.

#include "kinonav/optimization/TebConfig.h"

#include <string>
#include <vector>

namespace kinonav {

/// One limit of the robot against the trajectory's peak value of the same quantity.
struct LimitCheck {
  std::string name;   ///< the robot parameter ("max_vel_x", "acc_lim_y", ...)
  double limit = 0.0; ///< the robot's value (magnitude)
  double peak = 0.0;  ///< the largest magnitude in the limit's direction along the trajectory
  double excess() const { return peak > limit ? peak - limit : 0.0; }
  /// excess / limit; the absolute excess when the limit is 0.
  double relativeExcess() const { return limit > 0.0 ? excess() / limit : excess(); }
};

/// Footprint against the map along the trajectory (exact polygon vs occupied cells, sampled densely).
struct ClearanceCheck {
  bool checked = false;          ///< false without a map
  double min_clearance = 0.0;    ///< smallest footprint-to-obstacle distance [m], capped at `cap`
  double cap = 0.0;              ///< distances beyond this are not resolved
  double at_time = 0.0;          ///< when the minimum occurs
  int colliding_samples = 0;     ///< dense samples whose footprint overlaps an occupied cell
  int samples = 0;               ///< dense samples checked
  bool collisionFree() const { return colliding_samples == 0; }
};

struct TebReport {
  TebModel model = TebModel::Omni;
  std::vector<LimitCheck> limits;
  ClearanceCheck clearance;
  std::vector<std::string> leg_headings;  ///< heading strategy per leg ("hold", "face", ...)

  int poses = 0;
  double duration = 0.0;          ///< of the result [s]
  double input_duration = 0.0;    ///< of the input path [s] (0 when it had no timing)
  double initial_duration = 0.0;  ///< of the initial band (resized, stretched to the limits) [s]
  /// Objective R(B) = sum of squared residuals (eq. 24) with the final round's weights, of the
  /// initial band (resized, stretched to the limits) and of the result.
  /// weight_optimaltime * duration <= final_cost <= initial_cost.
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool fell_back_to_initial = false;  ///< the optimum was worse than the start (kept the start)
  int stretched_intervals = 0;        ///< intervals the final stretch lengthened to meet the limits
  int outer_iterations = 0;           ///< rounds solved, repair rounds included
  int repair_rounds = 0;              ///< of which collision-repair rounds (raised obstacle weight)
  /// The result still overlapped an obstacle after the repair rounds while the (stretched) start
  /// did not: the start was kept. fell_back_to_initial is set too.
  bool fell_back_for_collision = false;
  int solver_iterations = 0;  ///< Levenberg-Marquardt iterations, all rounds
  double solve_time = 0.0;    ///< wall time of the whole call [s]
  double init_time = 0.0;     ///< of which initialising the band [s]
  double check_time = 0.0;    ///< of which checking: footprint clearance (final and repair) and limits [s]
  bool time_budget_hit = false;

  /// The largest relativeExcess() of all limits.
  double worstRelativeExcess() const;
  /// The check with that name (nullptr if absent).
  const LimitCheck* limit(const std::string& name) const;
  /// Several lines for humans.
  std::string summary() const;
};

}  // namespace kinonav
