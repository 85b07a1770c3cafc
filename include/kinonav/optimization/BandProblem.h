#pragma once
/// \file
/// The band's least-squares problem (eq. 24) as plain data: parameter blocks (poses, intervals)
/// with their fixes and bounds, and residual blocks (the Ceres cost functions of residuals/ with
/// the blocks they read). TebOptimizer builds it once per round; BandSolver solves it directly and
/// toCeres() hands the same blocks, in the same order, to a ceres::Problem.

#include <ceres/cost_function.h>

#include <memory>
#include <unordered_map>
#include <vector>

namespace ceres {
class Problem;
}

namespace kinonav {

class BandProblem {
public:
  /// How much of a parameter block the solver may move.
  enum class Freedom {
    Free,         ///< every component
    Constant,     ///< none
    HeadingOnly,  ///< a pose with its position pinned: only component 2 (yaw)
  };
  struct Parameter {
    double* values = nullptr;
    int size = 0;
    Freedom freedom = Freedom::Free;
    bool bounded = false;  ///< component 0 >= lower (the intervals' dT >= dt_min)
    double lower = 0.0;
  };
  struct Residual {
    std::unique_ptr<ceres::CostFunction> cost;
    std::vector<int> parameters;  ///< indices into parameters()
  };

  /// Room for \p parameters parameter blocks and \p residuals residual blocks.
  void reserve(std::size_t parameters, std::size_t residuals);
  void addParameter(double* values, int size);
  void setConstant(double* values);
  void setHeadingOnly(double* values);
  void setLowerBound(double* values, double lower);
  /// Takes ownership of \p cost; every block of \p blocks must have been added.
  void addResidual(ceres::CostFunction* cost, std::vector<double*> blocks);

  const std::vector<Parameter>& parameters() const { return parameters_; }
  const std::vector<Residual>& residuals() const { return residuals_; }

  /// 1/2 sum r^2 over every residual block at the parameters' current values (Ceres' cost).
  double cost() const;
  /// Adds the same blocks, fixes and bounds in the same order to \p problem, which must not own
  /// the cost functions (Problem::Options::cost_function_ownership = DO_NOT_TAKE_OWNERSHIP).
  void toCeres(ceres::Problem& problem) const;

private:
  Parameter& parameterOf(double* values);
  std::vector<Parameter> parameters_;
  std::vector<Residual> residuals_;
  std::unordered_map<const double*, int> index_;
};

}  // namespace kinonav
