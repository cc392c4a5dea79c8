// QMP's parameters in OMPL's ParamSet: each declared with its range, each
// value parsed strictly and checked (a qmp::InputError otherwise). Private
// to planners/.
#pragma once

#include <ompl/base/GenericParam.h>

#include "qmp/planners/qmp.h"

namespace qmp::planners {

/// Declares every QMPSettings field as a parameter of `set` that reads and
/// writes `settings` (which must outlive `set`), plus `mode`.
void declareParams(ompl::base::ParamSet& set, QMPSettings& settings);

}  // namespace qmp::planners
