// bindPrimitive(), bindCollision() and bindPlanning(): the binding parts of the module cirrt._cirrt.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The parts of the module cirrt._cirrt, one file each, called in this order by Module.cpp (the classes a part
// uses in its signatures are bound by an earlier part).

#ifndef CIRRT_PYTHON_BINDINGS_
#define CIRRT_PYTHON_BINDINGS_

#include <nanobind/nanobind.h>

namespace cirrt_python
{
    /** \brief State, MinimumJerkPrimitive, InputFeasibilityChecker. */
    void bindPrimitive(nanobind::module_ &m);

    /** \brief World, Contact, RapidCollisionDetector, RestitutionCollisionModel. */
    void bindCollision(nanobind::module_ &m);

    /** \brief Problem, Plan, Trajectory (Segment, TrajectoryContact), Tree. */
    void bindPlanning(nanobind::module_ &m);
}  // namespace cirrt_python

#endif
