// Uses the installed cirrt headers and library: a primitive, its feasibility, and the OMPL state space.
#include <cirrt/primitive/InputFeasibilityChecker.h>
#include <cirrt/spaces/MulticopterStateSpace.h>

#include <ompl/base/ScopedState.h>

#include <iostream>
#include <memory>

int main()
{
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    const cirrt::MinimumJerkPrimitive p(zero, zero, zero, Eigen::Vector3d(1, 0, 0), zero, zero, 2.0);
    const cirrt::InputFeasibilityChecker checker(5.0, 30.0, 20.0, 0.002);
    auto space = std::make_shared<cirrt::MulticopterStateSpace>(3);
    ompl::base::RealVectorBounds bounds(3);
    bounds.setLow(-1);
    bounds.setHigh(1);
    space->setPositionBounds(bounds);
    space->setup();
    ompl::base::ScopedState<cirrt::MulticopterStateSpace> s(space);
    s->setTime(1.0);
    const bool ok = checker.check(p) == cirrt::InputFeasibility::Feasible && s->getTime() == 1.0;
    std::cout << "cost " << p.getCost() << ", " << toString(checker.check(p)) << std::endl;
    return ok ? 0 : 1;
}
