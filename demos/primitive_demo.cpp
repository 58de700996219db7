// primitive_demo: one minimum-jerk primitive's duration, cost, feasibility verdict and CSV samples.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// primitive_demo: the minimum-jerk primitive between two multicopter states (Zha and Mueller, ICRA 2021,
// Sec. II-A). Prints its duration, cost and input-feasibility verdict, and writes samples of position,
// velocity, acceleration, thrust, body rate and body-rate bound as CSV for demos/plot_primitive.py.
//
//   primitive_demo [--from px,py,pz,vx,vy,vz,ax,ay,az] [--to px,...,az] [--duration T]
//                  [--fmin F] [--fmax F] [--wmax W] [--min-section S] [--gravity gx,gy,gz]
//                  [--step S] [--csv FILE]
//
// Exits 2 on bad input, naming the option and the value.

#include <cirrt/primitive/InputFeasibilityChecker.h>

#include <ompl/util/Exception.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    struct BadInput
    {
        std::string message;
    };

    std::vector<double> parseList(const std::string &option, const std::string &text, std::size_t count)
    {
        std::vector<double> values;
        std::stringstream ss(text);
        std::string item;
        while (std::getline(ss, item, ','))
        {
            char *end = nullptr;
            const double v = std::strtod(item.c_str(), &end);
            if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
                throw BadInput{option + ": '" + item + "' in '" + text + "' is not a finite number"};
            values.push_back(v);
        }
        if (values.size() != count)
            throw BadInput{option + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text +
                           "'"};
        return values;
    }

    double parseNumber(const std::string &option, const std::string &text)
    {
        char *end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || std::isnan(v))
            throw BadInput{option + ": '" + text + "' is not a number"};
        return v;
    }

    void usage(std::ostream &out)
    {
        out << "usage: primitive_demo [--from px,py,pz,vx,vy,vz,ax,ay,az] [--to px,...,az] [--duration T]\n"
               "                      [--fmin F] [--fmax F] [--wmax W] [--min-section S] [--gravity gx,gy,gz]\n"
               "                      [--step S] [--csv FILE]\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    // Defaults: from hover at the origin to (2, 1, 0.5) flying at 1 m/s along x, in 1.5 s.
    std::vector<double> from{0, 0, 0, 0, 0, 0, 0, 0, 0};
    std::vector<double> to{2, 1, 0.5, 1, 0, 0, 0, 0, 0};
    std::vector<double> gravity{0, 0, -9.81};
    double duration = 1.5, fmin = 5.0, fmax = 30.0, wmax = 20.0, minSection = 0.002, step = 0.005;
    std::string csv;

    try
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string option = argv[i];
            if (option == "--help" || option == "-h")
            {
                usage(std::cout);
                return 0;
            }
            if (i + 1 >= argc)
                throw BadInput{option + ": missing value"};
            const std::string value = argv[++i];
            if (option == "--from")
                from = parseList(option, value, 9);
            else if (option == "--to")
                to = parseList(option, value, 9);
            else if (option == "--gravity")
                gravity = parseList(option, value, 3);
            else if (option == "--duration")
                duration = parseNumber(option, value);
            else if (option == "--fmin")
                fmin = parseNumber(option, value);
            else if (option == "--fmax")
                fmax = parseNumber(option, value);
            else if (option == "--wmax")
                wmax = parseNumber(option, value);
            else if (option == "--min-section")
                minSection = parseNumber(option, value);
            else if (option == "--step")
                step = parseNumber(option, value);
            else if (option == "--csv")
                csv = value;
            else
                throw BadInput{option + ": unknown option"};
        }
        if (!(step > 0.0) || !std::isfinite(step))
            throw BadInput{"--step: must be positive, got " + std::to_string(step)};
    }
    catch (const BadInput &e)
    {
        std::cerr << "primitive_demo: " << e.message << "\n";
        usage(std::cerr);
        return 2;
    }

    using V = Eigen::Vector3d;
    const V g(gravity[0], gravity[1], gravity[2]);
    try
    {
        const cirrt::MinimumJerkPrimitive p(V(from[0], from[1], from[2]), V(from[3], from[4], from[5]),
                                            V(from[6], from[7], from[8]), V(to[0], to[1], to[2]),
                                            V(to[3], to[4], to[5]), V(to[6], to[7], to[8]), duration);
        const cirrt::InputFeasibilityChecker checker(fmin, fmax, wmax, minSection, g);
        const cirrt::InputFeasibility verdict = checker.check(p);

        std::cout << "duration      " << p.getDuration() << " s\n"
                  << "jerk cost     " << p.getCost() << " m^2/s^5 (integral of ||jerk||^2)\n"
                  << "feasibility   " << cirrt::toString(verdict) << " (thrust in [" << fmin << ", " << fmax
                  << "] m/s^2, body rate <= " << wmax << " rad/s)\n";

        if (!csv.empty())
        {
            std::ofstream out(csv);
            if (!out)
            {
                std::cerr << "primitive_demo: --csv: cannot write '" << csv << "'\n";
                return 2;
            }
            out << "# duration " << p.getDuration() << "\n# cost " << p.getCost() << "\n# verdict "
                << cirrt::toString(verdict) << "\n# fmin " << fmin << "\n# fmax " << fmax << "\n# wmax " << wmax
                << "\n";
            out << "t,px,py,pz,vx,vy,vz,ax,ay,az,thrust,body_rate,body_rate_bound\n";
            const int n = static_cast<int>(std::ceil(p.getDuration() / step));
            for (int k = 0; k <= n; ++k)
            {
                const double t = std::min(p.getDuration(), k * step);
                const V x = p.position(t), v = p.velocity(t), a = p.acceleration(t);
                out << t << ',' << x[0] << ',' << x[1] << ',' << x[2] << ',' << v[0] << ',' << v[1] << ',' << v[2]
                    << ',' << a[0] << ',' << a[1] << ',' << a[2] << ',' << p.thrust(t, g) << ',' << p.bodyRate(t, g)
                    << ',' << p.bodyRateBound(t, g) << '\n';
            }
            std::cout << "samples       " << csv << "\n";
        }
    }
    catch (const ompl::Exception &e)
    {
        std::cerr << "primitive_demo: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
