// formatNumber() and formatVector() through a classic-locale ostringstream.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/primitive/Format.h"

#include <cmath>
#include <locale>
#include <sstream>

std::string cirrt::formatNumber(double value, int digits)
{
    if (std::isnan(value))
        return "nan";
    if (std::isinf(value))
        return value > 0.0 ? "inf" : "-inf";
    std::ostringstream s;
    s.imbue(std::locale::classic());  // a decimal point whatever the user's locale
    s.precision(digits);
    s << value;
    return s.str();
}

std::string cirrt::formatVector(const Eigen::Vector3d &v, unsigned int dimension, int digits)
{
    std::string s = "(";
    for (unsigned int i = 0; i < dimension && i < 3; ++i)
        s += (i > 0 ? ", " : "") + formatNumber(v[i], digits);
    return s + ")";
}
