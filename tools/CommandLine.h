/*********************************************************************
 * cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.
 * BSD 3-Clause License.
 *********************************************************************/

// What the command-line tools share: the error of a bad argument (exit status 2) and the number parser.

#ifndef CIRRT_TOOLS_COMMAND_LINE_
#define CIRRT_TOOLS_COMMAND_LINE_

#include <stdexcept>
#include <string>

namespace cirrt_tools
{
    /** \brief A bad command-line argument; the message names the option and the value. */
    struct BadInput : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    /** \brief \e text as a number in [\e lo, \e hi] (\e what says what it is: "number", "number of seconds").
        \throws BadInput naming \e option and \e text otherwise (trailing characters included). */
    inline double parseNumber(const std::string &option, const std::string &text, double lo, double hi,
                              const std::string &what = "number")
    {
        std::size_t used = 0;
        double value = 0.0;
        try
        {
            value = std::stod(text, &used);
        }
        catch (const std::exception &)
        {
            used = 0;
        }
        if (used != text.size() || !(value >= lo && value <= hi))
            throw BadInput(option + ": expected a " + what + " in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "], got '" + text + "'");
        return value;
    }
}  // namespace cirrt_tools

#endif
