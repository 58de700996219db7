// formatNumber() and formatVector(): numbers and vectors as C-locale text for messages, logs and CSV.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_PRIMITIVE_FORMAT_
#define CIRRT_PRIMITIVE_FORMAT_

#include <Eigen/Core>

#include <string>

namespace cirrt
{
    /** \brief \e value as text with at most \e digits significant digits, as <tt>printf("%.*g")</tt> writes it
        in the C locale ("0.25", "1e-06", "inf", "-inf", "nan"): how messages, logs and CSV files write numbers.
        17 digits give the double back exactly when read (strtod, std::from_chars). */
    std::string formatNumber(double value, int digits = 6);

    /** \brief The first \e dimension components of \e v as "(x, y)" or "(x, y, z)", each as formatNumber(). */
    std::string formatVector(const Eigen::Vector3d &v, unsigned int dimension, int digits = 6);
}  // namespace cirrt

#endif
