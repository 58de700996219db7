// cirrt::sim_checks::requirePositive() and requireNonNegative().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The checks of cirrt::sim's parameter structs (private to src/sim): an ompl::Exception naming the struct, the
// field and the value.

#ifndef CIRRT_SRC_SIM_PARAMETER_CHECKS_
#define CIRRT_SRC_SIM_PARAMETER_CHECKS_

#include "cirrt/primitive/Format.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <string>

namespace cirrt::sim_checks
{
    inline void requirePositive(double value, const char *owner, const char *name)
    {
        if (!std::isfinite(value) || value <= 0.0)
            throw ompl::Exception(std::string(owner) + ": " + name + " must be positive and finite, got " +
                                  formatNumber(value));
    }

    inline void requireNonNegative(double value, const char *owner, const char *name)
    {
        if (!std::isfinite(value) || value < 0.0)
            throw ompl::Exception(std::string(owner) + ": " + name + " must be non-negative and finite, got " +
                                  formatNumber(value));
    }
}  // namespace cirrt::sim_checks

#endif
