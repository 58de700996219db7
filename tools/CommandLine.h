// cirrt_tools: BadInput, parseNumber(), parseInteger(), parseShard(), ArgumentReader and tool data paths.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// What the command-line tools share: the error of a bad argument (exit status 2), the number parsers and the
// reader that walks argv.

#ifndef CIRRT_TOOLS_COMMAND_LINE_
#define CIRRT_TOOLS_COMMAND_LINE_

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace cirrt_tools
{
    /** \brief \e s in lower case (--planner names are case-insensitive). */
    inline std::string lower(std::string s)
    {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    }

    /** \brief A data file of the tools (a plot script): \e installed, relative to the running executable
        (bin/../share/cirrt/...), when it is there, else \e source (the source tree's). */
    inline std::string toolDataFile(const std::string &installed, const std::string &source)
    {
        std::error_code error;
        const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
        if (!error)
        {
            const std::filesystem::path path = exe.parent_path() / installed;
            if (std::filesystem::is_regular_file(path, error))
                return path.lexically_normal().string();
        }
        return source;
    }

    /** \brief The directory of the viewer's files (--html): share/cirrt/viewer/ beside the tools when installed,
        else the build tree's; empty when the tools were built without the viewer (CIRRT_VIEWER=OFF). */
    inline std::string viewerDirectory()
    {
#if defined(CIRRT_VIEWER_DIR) && defined(CIRRT_INSTALLED_VIEWER_DIR)
        const std::string page =
            toolDataFile(CIRRT_INSTALLED_VIEWER_DIR "/viewer.html", CIRRT_VIEWER_DIR "/viewer.html");
        return std::filesystem::path(page).parent_path().string();
#else
        return "";
#endif
    }

    /** \brief \e text as one word for /bin/sh: in single quotes, each ' written as '\\'' . */
    inline std::string shellQuote(const std::string &text)
    {
        std::string quoted = "'";
        for (char c : text)
            quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return quoted + "'";
    }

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

    /** \brief \e text as a finite number (strtod's syntax, the whole text), or nothing: for the options whose
        bounds and messages are their own. */
    inline std::optional<double> parseFinite(const std::string &text)
    {
        char *end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(value))
            return std::nullopt;
        return value;
    }

    /** \brief \e text as an integer >= \e minimum: decimal digits only, at most \e maxDigits of them.
        \throws BadInput "OPTION: expected EXPECTED, got 'TEXT'" otherwise, where an empty \e expected says
        "an integer >= MINIMUM". */
    inline unsigned long parseInteger(const std::string &option, const std::string &text, unsigned long minimum,
                                      const std::string &expected = "", std::size_t maxDigits = 12)
    {
        if (text.empty() || text.size() > maxDigits || text.find_first_not_of("0123456789") != std::string::npos ||
            std::stoul(text) < minimum)
            throw BadInput(option + ": expected " +
                           (expected.empty() ? "an integer >= " + std::to_string(minimum) : expected) + ", got '" +
                           text + "'");
        return std::stoul(text);
    }

    /** \brief Slice \e index of \e count of a sharded experiment (0 <= index < count). */
    struct Shard
    {
        unsigned long index = 0, count = 1;
    };

    /** \brief \e text ("I/N") as a shard: I and N as parseInteger() reads them (I >= 0, N >= \e minCount, with
        \e expected), then 0 <= I < N. \throws BadInput naming \e option and \e text otherwise. */
    inline Shard parseShard(const std::string &option, const std::string &text, unsigned long minCount,
                            const std::string &expected = "")
    {
        const auto slash = text.find('/');
        if (slash == std::string::npos)
            throw BadInput(option + ": expected I/N, got '" + text + "'");
        Shard shard;
        shard.index = parseInteger(option, text.substr(0, slash), 0, expected);
        shard.count = parseInteger(option, text.substr(slash + 1), minCount, expected);
        if (shard.count == 0 || shard.index >= shard.count)
            throw BadInput(option + ": expected 0 <= I < N, got '" + text + "'");
        return shard;
    }

    /** \brief Walks a tool's arguments: next() moves to the next one (an option's name or a positional
        argument), value() and the parsers take the current option's argument.

        \code
        for (cirrt_tools::ArgumentReader args(argc, argv); args.next();)
            if (args.current() == "--time")
                time = args.number(0.01, 3600);
            else if (args.isOption())
                throw args.unknownOption();
            else
                paths.push_back(args.current());
        \endcode */
    class ArgumentReader
    {
    public:
        ArgumentReader(int argc, char **argv) : argc_(argc), argv_(argv)
        {
        }

        /** \brief Move to the next argument; false after the last. */
        bool next()
        {
            if (index_ + 1 >= argc_)
                return false;
            current_ = argv_[++index_];
            return true;
        }

        /** \brief The current argument: an option's name or a positional argument. */
        const std::string &current() const
        {
            return current_;
        }

        /** \brief Whether the current argument is an option (it starts with '-'). */
        bool isOption() const
        {
            return !current_.empty() && current_[0] == '-';
        }

        /** \brief The current option's argument (the next one, whatever it is).
            \throws BadInput "OPTION: missing value" after the last argument. */
        std::string value()
        {
            if (index_ + 1 >= argc_)
                throw BadInput(current_ + ": missing value");
            return argv_[++index_];
        }

        /** \brief The current option's argument as parseNumber() reads it. */
        double number(double lo, double hi, const std::string &what = "number")
        {
            return parseNumber(current_, value(), lo, hi, what);
        }

        /** \brief The current option's argument as parseInteger() reads it, with "a non-negative integer". */
        unsigned long integer(std::size_t maxDigits = 12)
        {
            return parseInteger(current_, value(), 0, "a non-negative integer", maxDigits);
        }

        /** \brief The current option's argument as a positive integer ("an integer >= 1"). */
        unsigned long count()
        {
            return parseInteger(current_, value(), 1);
        }

        /** \brief The number of parallel jobs: an integer in [1, maxJobs] (more processes or threads than that
            only exhaust the machine). */
        unsigned long jobs()
        {
            const std::string text = value();
            const std::string expected = "an integer in [1, " + std::to_string(maxJobs) + "]";
            if (parseInteger(current_, text, 1, expected) > maxJobs)
                throw BadInput(current_ + ": expected " + expected + ", got '" + text + "'");
            return std::stoul(text);
        }

        /** \brief The largest --jobs. */
        static constexpr unsigned long maxJobs = 256;

        /** \brief The error of an unknown option: "OPTION: unknown option". */
        BadInput unknownOption() const
        {
            return BadInput(current_ + ": unknown option");
        }

    private:
        int argc_;
        char **argv_;
        int index_ = 0;
        std::string current_;
    };
}  // namespace cirrt_tools

#endif
