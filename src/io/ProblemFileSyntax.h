// cirrt::problem_file: Entry, readEntries(), Reader (typed, checked values) and readPlanners().
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// Private to the problem file parser (src/io/): the file's lines as entries, the typed reader of their values,
// and the [planner] section.

#ifndef CIRRT_SRC_IO_PROBLEM_FILE_SYNTAX_
#define CIRRT_SRC_IO_PROBLEM_FILE_SYNTAX_

#include "cirrt/io/ProblemFile.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <system_error>
#include <vector>

namespace cirrt::problem_file
{
    /** The axis letters, as the keys write them. */
    inline const char *const axisNames[] = {"x", "y", "z"};

    /** \e s without the whitespace program_options trims from keys and values. */
    std::string trim(const std::string &s);

    /** \e s in lower case (ASCII). */
    std::string lower(std::string s);

    /** One key = value line of the file. */
    struct Entry
    {
        std::string section;
        std::string key;  // without the section
        std::string value;
        int line{0};
    };

    /** The entries of a problem file in file order, read with boost::program_options (the keys of [problem] and
        [benchmark] registered, [planner] open) and matched with their lines (ProblemFileEntries.cpp).
        \throws ProblemFileError for a line that is no entry, an unknown section or key, or a key outside any
        section. */
    std::vector<Entry> readEntries(const std::string &text, const std::string &source);

    /** What a number must be. */
    enum class Range
    {
        Any,
        Positive,
        NonNegative,
        UnitInterval
    };

    /** The keys of [problem] and [benchmark] and the checks of their values. */
    class Reader
    {
    public:
        Reader(std::string source, const std::vector<Entry> &entries) : source_(std::move(source))
        {
            for (const Entry &e : entries)
            {
                if (e.section == "planner")
                    continue;
                const std::string full = e.section + "." + e.key;
                const auto [it, inserted] = entries_.emplace(full, e);
                if (!inserted)
                    fail(e, "given twice (first at line " + std::to_string(it->second.line) + " with '" +
                                it->second.value + "'), got '" + e.value + "' again");
            }
        }

        const std::string &source() const
        {
            return source_;
        }

        /** The entry of \e full ("problem.start.x"), or null. */
        const Entry *find(const std::string &full) const
        {
            const auto it = entries_.find(full);
            return it == entries_.end() ? nullptr : &it->second;
        }

        [[noreturn]] void fail(const Entry &e, const std::string &what) const
        {
            throw ProblemFileError(source_ + (e.line > 0 ? ": line " + std::to_string(e.line) : std::string()) +
                                          ": key '" + e.key + "' in [" + e.section + "]: " + what);
        }

        [[noreturn]] void missing(const std::string &full, const std::string &why) const
        {
            const auto dot = full.find('.');
            throw ProblemFileError(source_ + ": [" + full.substr(0, dot) + "]: key '" + full.substr(dot + 1) +
                                          "' missing (" + why + ")");
        }

        /** The number of an entry. */
        double real(const Entry &e, Range range = Range::Any, bool allowInfinity = false) const
        {
            const char *begin = e.value.data();
            const char *end = begin + e.value.size();
            if (end - begin > 1 && *begin == '+' && begin[1] != '-' && begin[1] != '+')
                ++begin;
            double x = 0.0;
            const auto result = std::from_chars(begin, end, x);
            if (e.value.empty() || result.ec != std::errc() || result.ptr != end)
                fail(e, "expected a number, got '" + e.value + "'");
            if (std::isnan(x) || (std::isinf(x) && !(allowInfinity && x > 0.0)))
                fail(e, std::string(allowInfinity ? "expected a number (or inf)" : "expected a finite number") +
                            ", got '" + e.value + "'");
            // larger magnitudes are no vehicle's or room's, and overflow the primitives' coefficients
            if (std::isfinite(x) && std::abs(x) > 1e6)
                fail(e, "out of range: the magnitude must be at most 1e6, got '" + e.value + "'");
            switch (range)
            {
                case Range::Any:
                    break;
                case Range::Positive:
                    if (!(x > 0.0))
                        fail(e, "must be positive, got '" + e.value + "'");
                    break;
                case Range::NonNegative:
                    if (!(x >= 0.0))
                        fail(e, "must not be negative, got '" + e.value + "'");
                    break;
                case Range::UnitInterval:
                    if (!(x >= 0.0 && x <= 1.0))
                        fail(e, "must be in [0, 1], got '" + e.value + "'");
                    break;
            }
            return x;
        }

        /** The number of \e full, or \e fallback when it is not given. */
        double real(const std::string &full, double fallback, Range range = Range::Any,
                    bool allowInfinity = false) const
        {
            const Entry *e = find(full);
            return e ? real(*e, range, allowInfinity) : fallback;
        }

        /** A positive integer. */
        unsigned long count(const Entry &e) const
        {
            unsigned long n = 0;
            const char *end = e.value.data() + e.value.size();
            const auto result = std::from_chars(e.value.data(), end, n);
            if (e.value.empty() || result.ec != std::errc() || result.ptr != end || n == 0 ||
                n > std::numeric_limits<unsigned int>::max())
                fail(e, "expected a positive integer, got '" + e.value + "'");
            return n;
        }

    private:
        std::string source_;
        std::map<std::string, Entry> entries_;
    };

    /** Add the [planner] entries of \e entries to \e problem, as OMPL.app reads them (PlannerSection.cpp).
        \throws ProblemFileError naming the line of a bad entry. */
    void readPlanners(const std::string &source, const std::vector<Entry> &entries, Problem &problem);
}  // namespace cirrt::problem_file

#endif
