// first_contact_reference: RapidCollisionDetector::firstContact() of primitives from standard input.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// The C++ side of tests/python/test_building_blocks.py's first-contact comparison: reads a world file, a vehicle
// radius and a time tolerance, then primitives (p0 v0 a0 p1 v1 a1 as 18 numbers and T, one per line) from standard
// input, and prints each one's RapidCollisionDetector::firstContact() result with 17 significant digits:
// "free", "indeterminate" or "contact t obstacle px py pz nx ny nz".

#include "cirrt/collision/RapidCollisionDetector.h"
#include "cirrt/collision/World.h"

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

int main(int argc, char **argv)
{
    if (argc != 4)
    {
        std::cerr << "usage: first_contact_reference WORLD RADIUS TOLERANCE < primitives\n";
        return 2;
    }
    try
    {
        const cirrt::RapidCollisionDetector detector(cirrt::World::load(argv[1]), std::stod(argv[2]),
                                                     std::stod(argv[3]));
        double x[19];
        while (true)
        {
            for (double &v : x)
                if (!(std::cin >> v))
                    return 0;
            const cirrt::MinimumJerkPrimitive p({x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]},
                                                {x[9], x[10], x[11]}, {x[12], x[13], x[14]}, {x[15], x[16], x[17]},
                                                x[18]);
            const cirrt::CollisionResult r = detector.firstContact(p);
            if (r.status == cirrt::CollisionStatus::Free)
                std::printf("free\n");
            else if (r.status == cirrt::CollisionStatus::Indeterminate)
                std::printf("indeterminate\n");
            else
            {
                const cirrt::Contact &c = r.contact;
                std::printf("contact %.17g %zu %.17g %.17g %.17g %.17g %.17g %.17g\n", c.time, c.obstacle, c.point.x(),
                            c.point.y(), c.point.z(), c.normal.x(), c.normal.y(), c.normal.z());
            }
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "first_contact_reference: " << e.what() << "\n";
        return 2;
    }
}
