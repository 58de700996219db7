// ImpactSensor: the specific-force residual, its spikes and impacts separated by the quiet time.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/ImpactSensor.h"

#include "cirrt/primitive/Format.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>

cirrt::ImpactSensor::ImpactSensor(double threshold, double quietTime)
  : threshold_(threshold), quietTime_(quietTime), lastSpike_(-std::numeric_limits<double>::infinity())
{
    if (!std::isfinite(threshold) || threshold <= 0.0)
        throw ompl::Exception("ImpactSensor: the threshold must be positive, got " + formatNumber(threshold));
    if (!std::isfinite(quietTime) || quietTime < 0.0)
        throw ompl::Exception("ImpactSensor: the quiet time must be non-negative, got " + formatNumber(quietTime));
}

cirrt::ImpactSensor::Reading cirrt::ImpactSensor::update(double t, const Eigen::Vector3d &specificForce,
                                                         double modelThrust)
{
    Reading reading;
    reading.residual = (specificForce - Eigen::Vector3d(0.0, 0.0, modelThrust)).norm();
    reading.spike = reading.residual > threshold_;
    if (reading.spike)
    {
        reading.impactStarted = t - lastSpike_ > quietTime_;
        lastSpike_ = t;
        inImpact_ = true;
    }
    else if (inImpact_)
    {
        reading.impactEnded = true;
        inImpact_ = false;
    }
    return reading;
}
