/// @file
/// @brief Deterministic uniform sampling of OMPL spaces from one RNG.
///
/// OMPL's state samplers each own an RNG seeded from a global generator,
/// which makes a planner's run depend on how many samplers exist. QMP draws
/// every random number from its own ompl::RNG, so a seed reproduces a run.
/// Supported: RealVector, SO2, SO3, SE2, SE3 and compounds of them.
#pragma once

#include <ompl/base/StateSpace.h>
#include <ompl/util/RandomNumbers.h>

namespace qmp::spaces {

/// Uniform sample of `space` within its bounds. @throws InputError for an
/// unsupported space type.
void sampleUniform(const ompl::base::StateSpace& space, ompl::RNG& rng, ompl::base::State* out);

/// Adds an offset uniform in a ball of radius `radius` to the real-vector
/// (translation) coordinates of `state` and a rotation of angle at most
/// `radius` to its SO2/SO3 parts, then clamps into the bounds (graph
/// thickening, heuristic b).
void perturbInBall(const ompl::base::StateSpace& space, ompl::RNG& rng, double radius,
                   ompl::base::State* state);

}  // namespace qmp::spaces
