#include "kinonav/optimization/BandProblem.h"

#include <ceres/manifold.h>
#include <ceres/problem.h>

#include <stdexcept>

namespace kinonav {

void BandProblem::reserve(std::size_t parameters, std::size_t residuals) {
  parameters_.reserve(parameters);
  index_.reserve(parameters);
  residuals_.reserve(residuals);
}

void BandProblem::addParameter(double* values, int size) {
  index_.emplace(values, static_cast<int>(parameters_.size()));
  Parameter p;
  p.values = values;
  p.size = size;
  parameters_.push_back(p);
}

BandProblem::Parameter& BandProblem::parameterOf(double* values) {
  const auto it = index_.find(values);
  if (it == index_.end()) throw std::logic_error("BandProblem: a parameter block that was not added");
  return parameters_[static_cast<std::size_t>(it->second)];
}

void BandProblem::setConstant(double* values) { parameterOf(values).freedom = Freedom::Constant; }

void BandProblem::setHeadingOnly(double* values) {
  Parameter& p = parameterOf(values);
  if (p.size != 3) throw std::logic_error("BandProblem: only a pose (x, y, theta) can keep its heading free");
  p.freedom = Freedom::HeadingOnly;
}

void BandProblem::setLowerBound(double* values, double lower) {
  Parameter& p = parameterOf(values);
  p.bounded = true;
  p.lower = lower;
}

void BandProblem::addResidual(ceres::CostFunction* cost, std::vector<double*> blocks) {
  Residual r;
  r.cost.reset(cost);
  r.parameters.reserve(blocks.size());
  for (double* b : blocks) {
    const auto it = index_.find(b);
    if (it == index_.end()) throw std::logic_error("BandProblem: a residual on a parameter block that was not added");
    r.parameters.push_back(it->second);
  }
  residuals_.push_back(std::move(r));
}

double BandProblem::cost() const {
  std::vector<double> r;
  std::vector<const double*> blocks;
  double total = 0.0;
  for (const Residual& res : residuals_) {
    r.resize(static_cast<std::size_t>(res.cost->num_residuals()));
    blocks.clear();
    for (int p : res.parameters) blocks.push_back(parameters_[static_cast<std::size_t>(p)].values);
    res.cost->Evaluate(blocks.data(), r.data(), nullptr);
    double block = 0.0;
    for (double v : r) block += v * v;
    total += 0.5 * block;
  }
  return total;
}

void BandProblem::toCeres(ceres::Problem& problem) const {
  for (const Parameter& p : parameters_) {
    problem.AddParameterBlock(p.values, p.size);
    if (p.freedom == Freedom::Constant) problem.SetParameterBlockConstant(p.values);
    if (p.freedom == Freedom::HeadingOnly) problem.SetManifold(p.values, new ceres::SubsetManifold(3, {0, 1}));
    if (p.bounded) problem.SetParameterLowerBound(p.values, 0, p.lower);
  }
  std::vector<double*> blocks;
  for (const Residual& r : residuals_) {
    blocks.clear();
    for (int p : r.parameters) blocks.push_back(parameters_[static_cast<std::size_t>(p)].values);
    problem.AddResidualBlock(r.cost.get(), nullptr, blocks);
  }
}

}  // namespace kinonav
