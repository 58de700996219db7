// ContactParameters::validate(): the first bad contact parameter, named with its value.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/ContactParameters.h"

#include "cirrt/primitive/Format.h"

#include <ompl/util/Exception.h>

#include <cmath>

void cirrt::ContactParameters::validate() const
{
    if (!std::isfinite(stiffness) || stiffness <= 0.0)
        throw ompl::Exception("ContactParameters: stiffness must be positive and finite, got " +
                              formatNumber(stiffness));
    if (!std::isfinite(damping) || damping < 0.0)
        throw ompl::Exception("ContactParameters: damping must be non-negative and finite, got " +
                              formatNumber(damping));
    if (!std::isfinite(impedance) || impedance <= 0.0 || impedance >= 1.0)
        throw ompl::Exception("ContactParameters: impedance must be in (0, 1), got " + formatNumber(impedance));
    if (!std::isfinite(friction) || friction < 0.0)
        throw ompl::Exception("ContactParameters: friction must be non-negative and finite, got " +
                              formatNumber(friction));
}
