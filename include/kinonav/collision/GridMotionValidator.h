#pragma once
/// \file
/// Exact motion validation for a point robot on the costmap (R² geometric planning with
/// PointValidityChecker): a straight segment is valid when every grid cell it passes through has a
/// cost below the checker's threshold. OMPL's DiscreteMotionValidator samples the segment at the
/// validity-checking resolution and so can cut the corner of a blocked cell by less than one
/// sample step (found by a test checking RRT-Connect paths at 1 cm); this one walks the cells
/// (Amanatides-Woo traversal, both neighbours where the segment passes exactly through a cell
/// corner), so nothing between samples is missed.

#include "kinonav/collision/PointValidityChecker.h"

#include <ompl/base/MotionValidator.h>

#include <memory>

namespace kinonav {

class GridMotionValidator : public ompl::base::MotionValidator {
public:
  /// \p si must use a PointValidityChecker (its costmap and threshold define validity);
  /// std::invalid_argument otherwise.
  explicit GridMotionValidator(const ompl::base::SpaceInformationPtr& si);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// \p lastValid gets the last valid state before the first blocked cell and its fraction of the
  /// segment (OMPL's convention: lastValid.second in [0, 1)).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

private:
  /// Fraction of the segment at which it first enters a blocked cell; 2.0 when it never does.
  double firstBlocked(const ompl::base::State* s1, const ompl::base::State* s2) const;

  std::shared_ptr<const PointValidityChecker> checker_;
};

}  // namespace kinonav
