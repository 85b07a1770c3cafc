#include "kinonav/optimization/TebConfig.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/YamlFields.h"

#include <cmath>
#include <functional>
#include <map>

namespace kinonav {

namespace {

// One entry per parameter: how to set it from text.
using Setter = std::function<void(TebConfig&, const std::string& value, const std::string& source,
                                  const std::string& name)>;

Setter number(double TebConfig::*field) {
  return [field](TebConfig& c, const std::string& value, const std::string& source, const std::string& name) {
    double v;
    if (!parseFiniteDouble(value, v)) throw InputError(source, name, "expected a finite number, got '" + value + "'");
    c.*field = v;
  };
}

Setter integer(int TebConfig::*field) {
  return [field](TebConfig& c, const std::string& value, const std::string& source, const std::string& name) {
    double v;
    if (!parseFiniteDouble(value, v) || v != std::floor(v) || std::fabs(v) > 1e9)
      throw InputError(source, name, "expected an integer, got '" + value + "'");
    c.*field = static_cast<int>(v);
  };
}

template <typename E>
Setter choice(E TebConfig::*field, std::map<std::string, E> options) {
  return [field, options](TebConfig& c, const std::string& value, const std::string& source, const std::string& name) {
    const auto it = options.find(value);
    if (it == options.end()) {
      std::string list;
      for (const auto& [k, _] : options) list += (list.empty() ? "" : ", ") + k;
      throw InputError(source, name, "expected one of " + list + ", got '" + value + "'");
    }
    c.*field = it->second;
  };
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"model", choice(&TebConfig::model, std::map<std::string, TebModel>{
                                              {"auto", TebModel::Auto}, {"omni", TebModel::Omni}, {"diff", TebModel::Diff}})},
      {"heading_init", choice(&TebConfig::heading_init, std::map<std::string, TebHeadingInit>{
                                                            {"auto", TebHeadingInit::Auto}, {"input", TebHeadingInit::Input}})},
      {"solver", choice(&TebConfig::solver, std::map<std::string, TebSolver>{
                                                {"band", TebSolver::Band}, {"ceres", TebSolver::Ceres}})},
      {"linear_solver",
       choice(&TebConfig::linear_solver, std::map<std::string, TebLinearSolver>{
                                             {"sparse_normal_cholesky", TebLinearSolver::SparseNormalCholesky},
                                             {"dense_schur", TebLinearSolver::DenseSchur},
                                             {"dense_qr", TebLinearSolver::DenseQr}})},
      {"dt_ref", number(&TebConfig::dt_ref)},
      {"dt_hysteresis", number(&TebConfig::dt_hysteresis)},
      {"dt_min", number(&TebConfig::dt_min)},
      {"min_samples", integer(&TebConfig::min_samples)},
      {"max_samples", integer(&TebConfig::max_samples)},
      {"no_outer_iterations", integer(&TebConfig::no_outer_iterations)},
      {"no_inner_iterations", integer(&TebConfig::no_inner_iterations)},
      {"initial_trust_region", number(&TebConfig::initial_trust_region)},
      {"final_trust_region", number(&TebConfig::final_trust_region)},
      {"no_collision_repair_rounds", integer(&TebConfig::no_collision_repair_rounds)},
      {"time_budget", number(&TebConfig::time_budget)},
      {"penalty_epsilon", number(&TebConfig::penalty_epsilon)},
      {"min_obstacle_dist", number(&TebConfig::min_obstacle_dist)},
      {"inflation_dist", number(&TebConfig::inflation_dist)},
      {"obstacle_search_dist", number(&TebConfig::obstacle_search_dist)},
      {"footprint_circles", integer(&TebConfig::footprint_circles)},
      {"weight_max_vel_x", number(&TebConfig::weight_max_vel_x)},
      {"weight_max_vel_y", number(&TebConfig::weight_max_vel_y)},
      {"weight_max_vel_theta", number(&TebConfig::weight_max_vel_theta)},
      {"weight_max_vel_trans", number(&TebConfig::weight_max_vel_trans)},
      {"weight_acc_lim_x", number(&TebConfig::weight_acc_lim_x)},
      {"weight_acc_lim_y", number(&TebConfig::weight_acc_lim_y)},
      {"weight_acc_lim_theta", number(&TebConfig::weight_acc_lim_theta)},
      {"weight_optimaltime", number(&TebConfig::weight_optimaltime)},
      {"weight_obstacle", number(&TebConfig::weight_obstacle)},
      {"weight_inflation", number(&TebConfig::weight_inflation)},
      {"weight_adapt_factor", number(&TebConfig::weight_adapt_factor)},
      {"weight_global_path", number(&TebConfig::weight_global_path)},
      {"weight_yaw_change", number(&TebConfig::weight_yaw_change)},
      {"weight_forward_motion", number(&TebConfig::weight_forward_motion)},
      {"weight_lateral_motion", number(&TebConfig::weight_lateral_motion)},
      {"weight_kinematics_nh", number(&TebConfig::weight_kinematics_nh)},
      {"weight_kinematics_forward_drive", number(&TebConfig::weight_kinematics_forward_drive)},
      {"force_reinit_new_goal_dist", number(&TebConfig::force_reinit_new_goal_dist)},
      {"force_reinit_new_goal_angular", number(&TebConfig::force_reinit_new_goal_angular)},
  };
  return table;
}

}  // namespace

const char* toString(TebModel model) {
  switch (model) {
    case TebModel::Auto: return "auto";
    case TebModel::Omni: return "omni";
    case TebModel::Diff: return "diff";
  }
  return "?";
}

void TebConfig::set(const std::string& name, const std::string& value, const std::string& source) {
  const auto it = setters().find(name);
  if (it == setters().end()) throw InputError(source, name, "unknown TEB parameter");
  it->second(*this, value, source, name);
}

std::vector<std::string> TebConfig::parameterNames() {
  std::vector<std::string> names;
  for (const auto& [k, _] : setters()) names.push_back(k);
  return names;
}

TebConfig TebConfig::fromYaml(const std::string& path) {
  const YamlFields fields(loadYamlFile(path), path);
  TebConfig config;
  for (const auto& entry : fields.node()) {
    const std::string key = entry.first.as<std::string>();
    if (!entry.second.IsScalar()) fields.fail(key, "expected a scalar value");
    config.set(key, entry.second.as<std::string>(), path);
  }
  config.validate(path);
  return config;
}

void TebConfig::validate(const std::string& source) const {
  auto fail = [&](const std::string& field, const std::string& problem, double value) {
    throw InputError(source, field, problem + ", got " + std::to_string(value));
  };
  if (!(dt_ref > 0.0)) fail("dt_ref", "must be > 0", dt_ref);
  if (!(dt_hysteresis >= 0.0 && dt_hysteresis < dt_ref)) fail("dt_hysteresis", "must be in [0, dt_ref)", dt_hysteresis);
  if (!(dt_min > 0.0 && dt_min < dt_ref - dt_hysteresis)) fail("dt_min", "must be in (0, dt_ref - dt_hysteresis)", dt_min);
  if (min_samples < 2) fail("min_samples", "must be >= 2", min_samples);
  if (max_samples < min_samples) fail("max_samples", "must be >= min_samples", max_samples);
  if (no_outer_iterations < 1) fail("no_outer_iterations", "must be >= 1", no_outer_iterations);
  if (no_inner_iterations < 1) fail("no_inner_iterations", "must be >= 1", no_inner_iterations);
  for (const auto& [name, radius] : {std::pair<const char*, double>{"initial_trust_region", initial_trust_region},
                                     {"final_trust_region", final_trust_region}})
    if (!(radius > 0.0) || !std::isfinite(radius)) fail(name, "must be a finite number > 0", radius);
  if (no_collision_repair_rounds < 0) fail("no_collision_repair_rounds", "must be >= 0", no_collision_repair_rounds);
  if (!std::isfinite(time_budget)) fail("time_budget", "must be finite", time_budget);
  if (!(penalty_epsilon >= 0.0)) fail("penalty_epsilon", "must be >= 0", penalty_epsilon);
  if (!(min_obstacle_dist >= 0.0)) fail("min_obstacle_dist", "must be >= 0", min_obstacle_dist);
  if (!(inflation_dist >= 0.0)) fail("inflation_dist", "must be >= 0", inflation_dist);
  if (!(obstacle_search_dist >= 0.0)) fail("obstacle_search_dist", "must be >= 0", obstacle_search_dist);
  if (footprint_circles < 0 || footprint_circles > 16) fail("footprint_circles", "must be in [0, 16]", footprint_circles);
  const std::vector<std::pair<const char*, double>> weights = {
      {"weight_max_vel_x", weight_max_vel_x},         {"weight_max_vel_y", weight_max_vel_y},
      {"weight_max_vel_theta", weight_max_vel_theta}, {"weight_max_vel_trans", weight_max_vel_trans},
      {"weight_acc_lim_x", weight_acc_lim_x},         {"weight_acc_lim_y", weight_acc_lim_y},
      {"weight_acc_lim_theta", weight_acc_lim_theta}, {"weight_obstacle", weight_obstacle},
      {"weight_inflation", weight_inflation},         {"weight_global_path", weight_global_path},
      {"weight_yaw_change", weight_yaw_change},       {"weight_forward_motion", weight_forward_motion},
      {"weight_lateral_motion", weight_lateral_motion}, {"weight_kinematics_nh", weight_kinematics_nh},
      {"weight_kinematics_forward_drive", weight_kinematics_forward_drive},
      {"force_reinit_new_goal_dist", force_reinit_new_goal_dist},
      {"force_reinit_new_goal_angular", force_reinit_new_goal_angular}};
  for (const auto& [name, w] : weights)
    if (!(w >= 0.0) || !std::isfinite(w)) fail(name, "must be a finite number >= 0", w);
  if (!(weight_optimaltime > 0.0) || !std::isfinite(weight_optimaltime))
    fail("weight_optimaltime", "must be > 0", weight_optimaltime);
  if (!(weight_adapt_factor >= 1.0) || !std::isfinite(weight_adapt_factor))
    fail("weight_adapt_factor", "must be >= 1", weight_adapt_factor);
}

}  // namespace kinonav
