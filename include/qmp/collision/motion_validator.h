/// @file
/// @brief Discrete motion validity with a resolution in metres.
///
/// The rule: a motion s1 -> s2 is checked at n + 1 evenly spaced states,
/// n = ceil(D(s1, s2) / resolution), where D is an upper bound on how far
/// any point of the robot moves between s1 and s2 (in metres, or in the
/// scene's units). If no robot point moves more than the thickness of the
/// robot's thinnest part between two checked states, the robot cannot pass
/// through an obstacle unseen; so the default resolution is derived from
/// the geometry by whoever builds the level.
#pragma once

#include <functional>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

namespace qmp::collision {

/// Upper bound on the displacement of any robot point between two states.
using DisplacementBound =
    std::function<double(const ompl::base::State*, const ompl::base::State*)>;

class DisplacementMotionValidator : public ompl::base::MotionValidator {
 public:
  DisplacementMotionValidator(const ompl::base::SpaceInformationPtr& si, DisplacementBound bound,
                              double resolution);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  double resolution() const { return resolution_; }
  /// Number of intermediate steps the check of s1 -> s2 uses.
  unsigned steps(const ompl::base::State* s1, const ompl::base::State* s2) const;

 private:
  DisplacementBound bound_;
  double resolution_;
};

}  // namespace qmp::collision
