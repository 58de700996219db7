// TrajectorySampleGrid: a trajectory's sample times every step (and at every segment end), counted and visited.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PLANNERS_TRAJECTORY_SAMPLE_GRID_
#define CIRRT_PLANNERS_TRAJECTORY_SAMPLE_GRID_

#include "cirrt/planners/MulticopterTrajectory.h"

#include <Eigen/Core>

#include <cstddef>
#include <iterator>

namespace cirrt
{
    /** \brief One sample of a trajectory on a TrajectorySampleGrid (a row of writeTrajectoryCsv()). */
    struct TrajectorySample
    {
        /** \brief Trajectory time. */
        double t{0.0};
        /** \brief Position, velocity and acceleration (after a contact at t: the post-collision state). */
        KinematicState state;
        Eigen::Vector3d jerk{Eigen::Vector3d::Zero()};
        /** \brief Mass-normalised thrust \f$\|a - g\|\f$ (m/s^2). */
        double thrust{0.0};
        /** \brief MinimumJerkPrimitive::bodyRateBound() (rad/s, inf without thrust). */
        double bodyRateBound{0.0};
        /** \brief Index of the segment sampled. */
        std::size_t segment{0};
        /** \brief Contacts at or since the previous sample. */
        int contacts{0};
    };

    /** \brief The samples of a MulticopterTrajectory every \e step seconds, as a range: size() samples, visited
        in time order by its iterators, one at a time (none is stored), so that the count and the visit are one
        definition.

        Sample i < size() - 1 is at start + i step, the last one at the end (grid times within 1e-9 s of the end
        are not taken: the end replaces them). A sample within 1e-9 s of a segment boundary is taken exactly at
        the boundary; at a joint the state is the later segment's (after a contact, the post-collision state).
        A sample's contacts are those at or since the previous sample (the last sample takes any left). An empty
        trajectory has no samples. The trajectory must outlive the grid and its iterators.
        \code
        for (const TrajectorySample &s : TrajectorySampleGrid(trajectory, 0.01, gravity))
            use(s.t, s.state.position);
        \endcode */
    class TrajectorySampleGrid
    {
    public:
        /** \throws ompl::Exception when \e step is not positive and finite or gives more than 10^15 samples. */
        TrajectorySampleGrid(const MulticopterTrajectory &trajectory, double step, const Eigen::Vector3d &gravity);

        /** \brief The number of samples, without computing them. */
        std::size_t size() const
        {
            return size_;
        }

        /** \brief The grid's input iterator: reading a sample computes it; contacts are counted on the way. */
        class Iterator
        {
        public:
            using iterator_category = std::input_iterator_tag;
            using value_type = TrajectorySample;
            using difference_type = std::ptrdiff_t;
            using pointer = const TrajectorySample *;
            using reference = const TrajectorySample &;

            const TrajectorySample &operator*() const
            {
                return sample_;
            }
            const TrajectorySample *operator->() const
            {
                return &sample_;
            }
            Iterator &operator++();
            bool operator==(const Iterator &other) const
            {
                return index_ == other.index_;
            }
            bool operator!=(const Iterator &other) const
            {
                return index_ != other.index_;
            }

        private:
            friend class TrajectorySampleGrid;
            Iterator(const TrajectorySampleGrid &grid, std::size_t index);
            void compute();

            const TrajectorySampleGrid *grid_;
            std::size_t index_;
            std::size_t nextCollision_{0};
            TrajectorySample sample_;
        };

        Iterator begin() const
        {
            return {*this, 0};
        }
        Iterator end() const
        {
            return {*this, size_};
        }

    private:
        const MulticopterTrajectory *trajectory_;
        double step_;
        Eigen::Vector3d gravity_;
        std::size_t size_{0};
    };
}  // namespace cirrt

#endif
