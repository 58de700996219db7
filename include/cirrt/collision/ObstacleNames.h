// ObstacleNames: the names of a World's compact obstacles, by range or their own, computed on demand.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_OBSTACLE_NAMES_
#define CIRRT_COLLISION_OBSTACLE_NAMES_

#include <cstddef>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief The names of a World's compact obstacles, computed on demand instead of stored one by one: an
        obstacle without a name is obstacle_<index>; the boxes of one OctoMap form a range named <prefix>_<k>
        (k from 0); a box may have a name of its own. A few bytes per range, nothing per unnamed box. */
    class ObstacleNames
    {
    public:
        /** \brief Obstacles [first, first + count) are <prefix>_0, <prefix>_1, ... (appended in index order). */
        void addRange(std::size_t first, std::size_t count, std::string prefix);

        /** \brief Obstacle \e index is \e name (appended in index order). */
        void addName(std::size_t index, std::string name);

        /** \brief The name of obstacle \e index: its own, its range's, or obstacle_<index>. */
        std::string name(std::size_t index) const;

        /** \brief Append to \e out every index that may be called \e name (a superset: check with name()). */
        void candidates(const std::string &name, std::vector<std::size_t> &out) const;

    private:
        struct Range
        {
            std::size_t first, count;
            std::string prefix;
            bool numbered;
        };

        const Range *find(std::size_t index) const;

        std::vector<Range> ranges_;  // by first, disjoint
    };
}  // namespace cirrt

#endif
