// MulticopterStateSpace: OMPL space of position, velocity, acceleration and time; distance, interpolation.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SPACES_MULTICOPTER_STATE_SPACE_
#define CIRRT_SPACES_MULTICOPTER_STATE_SPACE_

#include "cirrt/primitive/KinematicState.h"
#include "cirrt/primitive/MinimumJerkPrimitive.h"

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>

#include <Eigen/Core>

namespace cirrt
{
    /** \brief The state space of the planner: a multicopter's position, velocity, acceleration and time.

        The nodes of the seed paper's tree are state-time pairs \f$(s, t)\f$ with \f$s = (p, v, a)\f$
        (Zha and Mueller, ICRA 2021, Sec. II-A and III-B). This is an OMPL CompoundStateSpace of four
        subspaces, in this order: position, velocity and acceleration (each a RealVectorStateSpace of
        dimension 2 or 3) and time (a TimeStateSpace bounded to [0, horizon]).

        Dimension 3 is full 3D flight. Dimension 2 is planar flight in the x-y plane with gravity along -z:
        the vehicle holds its altitude, and the z components seen by the primitive are zero.

        <b>Distance.</b> distance(a, b) is the weighted sum (subspace weights, all 1 by default, settable with
        setSubspaceWeight()) of the Euclidean distances of position, velocity and acceleration, plus the time
        term \f$\Delta t\f$ when \f$t_b \ge t_a\f$ and \f$\kappa_t |\Delta t|\f$ when \f$t_b < t_a\f$, where
        \f$\kappa_t\f$ is the backward-time factor (default 10, setBackwardTimeFactor()). Motion only runs
        forward in time, so a state later in time is a poor start towards an earlier one; the factor makes
        nearest-neighbour queries of OMPL planners prefer earlier nodes while keeping the distance continuous,
        zero only between equal states, and true to the triangle inequality (a quasi-metric). It is not
        symmetric (unless the factor is 1), so isMetricSpace() and hasSymmetricDistance() are false and OMPL
        picks a nearest-neighbour structure that does not assume symmetry.

        <b>Interpolation.</b> interpolate(from, to, s, state) with \f$t_{to} > t_{from}\f$ follows the
        minimum-jerk primitive from \e from to \e to (duration \f$t_{to} - t_{from}\f$) and returns its state
        at time \f$t_{from} + s (t_{to} - t_{from})\f$, so OMPL tools that interpolate see the motion the
        planner means. Where time does not increase there is no such motion, and each component is
        interpolated linearly. Interpolation is therefore not symmetric (hasSymmetricInterpolate() is false).

        The default projection is the position. */
    class MulticopterStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        /** \brief A multicopter state: position, velocity and acceleration as Eigen maps, and time. */
        class StateType : public ompl::base::CompoundStateSpace::StateType
        {
        public:
            using Map = Eigen::Map<Eigen::VectorXd>;
            using ConstMap = Eigen::Map<const Eigen::VectorXd>;

            explicit StateType(unsigned int dimension) : dimension_(dimension) {}

            /** \brief Number of spatial dimensions, 2 or 3. */
            unsigned int getDimension() const
            {
                return dimension_;
            }

            /** \brief Position (m). */
            Map position()
            {
                return Map(as<ompl::base::RealVectorStateSpace::StateType>(0)->values, dimension_);
            }
            /** \copydoc position() */
            ConstMap position() const
            {
                return ConstMap(as<ompl::base::RealVectorStateSpace::StateType>(0)->values, dimension_);
            }

            /** \brief Velocity (m/s). */
            Map velocity()
            {
                return Map(as<ompl::base::RealVectorStateSpace::StateType>(1)->values, dimension_);
            }
            /** \copydoc velocity() */
            ConstMap velocity() const
            {
                return ConstMap(as<ompl::base::RealVectorStateSpace::StateType>(1)->values, dimension_);
            }

            /** \brief Acceleration (m/s^2). */
            Map acceleration()
            {
                return Map(as<ompl::base::RealVectorStateSpace::StateType>(2)->values, dimension_);
            }
            /** \copydoc acceleration() */
            ConstMap acceleration() const
            {
                return ConstMap(as<ompl::base::RealVectorStateSpace::StateType>(2)->values, dimension_);
            }

            /** \brief Time (s). */
            double getTime() const
            {
                return as<ompl::base::TimeStateSpace::StateType>(3)->position;
            }

            /** \brief Set the time (s). */
            void setTime(double time)
            {
                as<ompl::base::TimeStateSpace::StateType>(3)->position = time;
            }

            /** \brief Position as a 3-vector (z = 0 in planar problems). */
            Eigen::Vector3d position3() const
            {
                return widen(position());
            }

            /** \brief Velocity as a 3-vector (z = 0 in planar problems). */
            Eigen::Vector3d velocity3() const
            {
                return widen(velocity());
            }

            /** \brief Acceleration as a 3-vector (z = 0 in planar problems). */
            Eigen::Vector3d acceleration3() const
            {
                return widen(acceleration());
            }

            /** \brief Position, velocity and acceleration as 3-vectors (z = 0 in planar problems). */
            KinematicState kinematicState() const
            {
                return {position3(), velocity3(), acceleration3()};
            }

            /** \brief Set position, velocity and acceleration from 3-vectors (z ignored in planar problems). */
            void setFromVectors(const Eigen::Vector3d &p, const Eigen::Vector3d &v, const Eigen::Vector3d &a)
            {
                position() = p.head(dimension_);
                velocity() = v.head(dimension_);
                acceleration() = a.head(dimension_);
            }

        private:
            Eigen::Vector3d widen(const ConstMap &x) const
            {
                Eigen::Vector3d r = Eigen::Vector3d::Zero();
                r.head(dimension_) = x;
                return r;
            }

            unsigned int dimension_;
        };

        /** \brief Create the space for \e dimension 2 (planar) or 3 (3D) with time in [0, \e timeHorizon] s.

            Velocity bounds default to [-10, 10] m/s and acceleration bounds to [-20, 20] m/s^2 per axis.
            Position bounds have no default: set them with setPositionBounds() before setup().
            \throws ompl::Exception if \e dimension is not 2 or 3 or \e timeHorizon is not positive and finite. */
        explicit MulticopterStateSpace(unsigned int dimension = 3, double timeHorizon = 10.0);

        ~MulticopterStateSpace() override = default;

        /** \brief Number of spatial dimensions, 2 or 3. */
        unsigned int getSpatialDimension() const
        {
            return dimension_;
        }

        /** \brief Bounds of the position (one entry per axis). \throws ompl::Exception on a size mismatch or
            low > high. */
        void setPositionBounds(const ompl::base::RealVectorBounds &bounds);
        /** \brief Bounds of the velocity. */
        void setVelocityBounds(const ompl::base::RealVectorBounds &bounds);
        /** \brief Bounds of the acceleration. */
        void setAccelerationBounds(const ompl::base::RealVectorBounds &bounds);
        /** \brief The same bounds [\e low, \e high] on every axis of the velocity. */
        void setVelocityBounds(double low, double high);
        /** \brief The same bounds [\e low, \e high] on every axis of the acceleration. */
        void setAccelerationBounds(double low, double high);
        /** \brief Time runs in [0, \e horizon]. \throws ompl::Exception unless \e horizon is positive and finite. */
        void setTimeHorizon(double horizon);

        /** \brief Sample positions from \e bounds instead of the position bounds (a box inside them: samples
            where the planner may look for nodes, while trajectories may use the whole position bounds). The
            default state sampler and CIRRTstar use them. \throws ompl::Exception on a size mismatch or
            low >= high; setup() throws if the box is not inside the position bounds. */
        void setPositionSamplingBounds(const ompl::base::RealVectorBounds &bounds);
        /** \brief Sample positions from the position bounds again (the default). */
        void clearPositionSamplingBounds();
        /** \brief The box positions are sampled from: the sampling bounds if set, else the position bounds. */
        const ompl::base::RealVectorBounds &getPositionSamplingBounds() const;
        bool hasPositionSamplingBounds() const
        {
            return hasSamplingBounds_;
        }

        const ompl::base::RealVectorBounds &getPositionBounds() const;
        const ompl::base::RealVectorBounds &getVelocityBounds() const;
        const ompl::base::RealVectorBounds &getAccelerationBounds() const;
        double getTimeHorizon() const;

        /** \brief Factor on a backward step in time in distance() (see the class description); at least 1. */
        void setBackwardTimeFactor(double factor);
        double getBackwardTimeFactor() const
        {
            return backwardTimeFactor_;
        }

        /** \brief The minimum-jerk primitive from \e from to \e to (fully specified end state, duration
            \f$t_{to} - t_{from}\f$). \throws ompl::Exception if time does not increase. */
        MinimumJerkPrimitive primitive(const ompl::base::State *from, const ompl::base::State *to) const;

        bool isMetricSpace() const override
        {
            return false;
        }
        bool hasSymmetricDistance() const override;
        bool hasSymmetricInterpolate() const override
        {
            return false;
        }

        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        double getMaximumExtent() const override;
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;

        ompl::base::State *allocState() const override;

        /** \brief Uniform samples take their position from getPositionSamplingBounds() (the other components
            and the near and Gaussian samples as OMPL's compound sampler). */
        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;

        void registerProjections() override;
        void setup() override;

        /** \brief OMPL's sanity checks, without the symmetry check when the distance is not symmetric. */
        void sanityChecks() const override;

    private:
        unsigned int dimension_;
        double backwardTimeFactor_{10.0};
        ompl::base::RealVectorBounds samplingBounds_{1};
        bool hasSamplingBounds_{false};
    };
}  // namespace cirrt

#endif
