// VehicleParameters::fromProblem() and validate().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/VehicleParameters.h"

#include "ParameterChecks.h"

#include "cirrt/io/ProblemFile.h"
#include "cirrt/primitive/Format.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <string>

namespace
{
    void requirePositive(double value, const char *name)
    {
        cirrt::sim_checks::requirePositive(value, "VehicleParameters", name);
    }
}  // namespace

cirrt::VehicleParameters cirrt::VehicleParameters::fromProblem(const Problem &problem)
{
    VehicleParameters vehicle;
    vehicle.cageRadius = problem.vehicleRadius > 0.0 ? problem.vehicleRadius : kDefaultCageRadius;
    vehicle.thrustMin = problem.thrustMin;
    vehicle.thrustMax = problem.thrustMax;
    vehicle.validate();
    return vehicle;
}

void cirrt::VehicleParameters::validate() const
{
    requirePositive(mass, "mass");
    requirePositive(inertia.x(), "inertia x");
    requirePositive(inertia.y(), "inertia y");
    requirePositive(inertia.z(), "inertia z");
    for (int i = 0; i < 3; ++i)
        if (inertia[i] > inertia[(i + 1) % 3] + inertia[(i + 2) % 3])
            throw ompl::Exception("VehicleParameters: inertia " + formatVector(inertia, 3) +
                                  " violates the triangle inequality (no rigid body has it)");
    requirePositive(armLength, "arm length");
    requirePositive(cageRadius, "cage radius");
    requirePositive(motorTimeConstant, "motor time constant");
    if (!std::isfinite(yawMomentRatio) || yawMomentRatio < 0.0)
        throw ompl::Exception("VehicleParameters: yaw moment ratio must be non-negative and finite, got " +
                              formatNumber(yawMomentRatio));
    if (!std::isfinite(thrustMin) || !std::isfinite(thrustMax) || thrustMin < 0.0 || thrustMin >= thrustMax)
        throw ompl::Exception("VehicleParameters: thrust limits must be finite with 0 <= min < max, got min " +
                              formatNumber(thrustMin) + ", max " + formatNumber(thrustMax));
}
