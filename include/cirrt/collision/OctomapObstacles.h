// OctomapSettings, mergeCells() and readOctomap(): an OctoMap file's occupied space as few merged boxes.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_COLLISION_OCTOMAP_OBSTACLES_
#define CIRRT_COLLISION_OCTOMAP_OBSTACLES_

#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cirrt
{
    /** \brief How an OctoMap becomes obstacles. */
    struct OctomapSettings
    {
        /** \brief Treat unknown space (cells the map has no node for) inside \e bounds as occupied; the default
            treats it as free (a map's unknown space is usually outside the sensor's view, and a planner that
            may not enter it finds nothing beyond the first wall). Needs \e bounds. */
        bool unknownOccupied{false};
        /** \brief Only the cells inside this box become obstacles (cells are clipped at it). */
        std::optional<Eigen::AlignedBox3d> bounds;
        /** \brief Refuse maps with more nodes than this (the file's header says how many, before any is read),
            and occupied space of more finest-resolution cells than \e maxCells (coarse leaves count as the cells
            they cover): a clear error instead of memory exhausted. */
        std::size_t maxNodes{20000000}, maxCells{50000000};
    };

    /** \brief The occupied space of an OctoMap as few axis-aligned boxes. */
    struct OctomapObstacles
    {
        /** \brief The merged boxes (disjoint, their union exactly the occupied cells). */
        std::vector<Eigen::AlignedBox3d> boxes;
        /** \brief The map's resolution (m), its node count, its occupied leaves, and the finest-resolution cells
            they cover. */
        double resolution{0.0};
        std::size_t nodes{0}, occupiedLeaves{0}, cells{0};
    };

    /** \brief A box of grid cells: the cells [min, max] (inclusive) on each axis. */
    struct CellBox
    {
        Eigen::Vector3i min, max;
    };

    /** \brief Greedy merging of grid cells into boxes: cells are taken in order (z, then y, then x), and from
        each cell not yet covered a box grows along x while the next cell is free to take, then along y while the
        whole next row is, then along z while the whole next layer is. The boxes are disjoint and cover exactly
        the given cells (duplicates are ignored). Coordinates must be in [-2^20, 2^20) (OctoMap's keys are in
        [0, 2^16)); \throws ompl::Exception otherwise. For walls, floors and pillars of a map this gives a few boxes
        per flat surface instead of one per voxel. */
    std::vector<CellBox> mergeCells(std::vector<Eigen::Vector3i> cells);

    /** \brief Read an OctoMap file and turn its occupied leaves (by the map's own occupancy threshold) into merged
        boxes. Read are what octomap itself reads: a .bt (binary) file of any occupancy tree (OcTree, ColorOcTree,
        OcTreeStamped, ...: the binary format holds occupancy only, whatever its header's "id" says), and a .ot
        (full) file of an OcTree, ColorOcTree or OcTreeStamped (the colours and time stamps are not used).
        Before octomap reads a byte of the data, the header is checked and the node stream walked (octomap's readers
        trust it: corrupt child bits make them read for ever, until memory is exhausted).
        \throws ompl::Exception naming the file and what is wrong: it cannot be opened, it is not an OctoMap file
        (its first line), a .ot of another tree type (the type named), its header has no "id", no or a bad "res"
        (not positive) or "size", more nodes than settings.maxNodes, the data is truncated or corrupt (the file
        ends before the header's node count, more nodes than it, a tree deeper than octomap's 16 levels), the
        occupied space exceeds settings.maxCells, or unknownOccupied without bounds. */
    OctomapObstacles readOctomap(const std::string &path, const OctomapSettings &settings = OctomapSettings{});
}  // namespace cirrt

#endif
