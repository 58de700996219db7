// makePlannerSetup()'s parameters, with OMPL's warning kept as the error; planner entry helpers.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/setup/PlannerSetup.h"

#include "cirrt/planners/CIRRTstar.h"
#include "cirrt/setup/ControlSetup.h"
#include "cirrt/setup/PlannerRegistry.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <string>

namespace
{
    /** While it lives, OMPL's warnings are kept (the last one), not printed: params().setParam() reports a setter's
        std::invalid_argument only as a warning and false. OMPL's output handler is process-wide: one capture at a
        time (a second thread's would restore a handler already destroyed). */
    class WarningCapture : public ompl::msg::OutputHandler
    {
    public:
        WarningCapture()
          : lock_(mutex()), previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(std::min(level_, ompl::msg::LOG_WARN));
        }
        ~WarningCapture() override
        {
            ompl::msg::useOutputHandler(previous_);
            ompl::msg::setLogLevel(level_);
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *filename, int line) override
        {
            if (level >= ompl::msg::LOG_WARN)
                last_ = text;
            else if (previous_ != nullptr && level >= level_)
                previous_->log(text, level, filename, line);
        }
        /** \brief The setter's message (OMPL's prefix removed), or "bad value" without one. */
        std::string reason() const
        {
            const std::size_t colon = last_.find("': ");
            return last_.empty() ? "bad value" : colon == std::string::npos ? last_ : last_.substr(colon + 3);
        }

    private:
        static std::mutex &mutex()
        {
            static std::mutex m;
            return m;
        }

        std::lock_guard<std::mutex> lock_;
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel level_;
        std::string last_;
    };

    /** Why a number \e given was not taken as it is: OMPL converts with boost::lexical_cast, which reads "-1" as
        4294967295 for an unsigned parameter and an integer parameter's "1.5" as 1 without a word. Empty when the
        parameter reads back as the same number (or when either side is not a number: booleans, names). */
    std::string readBackDiffers(const std::string &given, const std::string &stored)
    {
        const auto number = [](const std::string &text, double &x)
        {
            const char *begin = text.c_str();
            char *end = nullptr;
            x = std::strtod(begin, &end);
            return end != begin && *end == '\0';
        };
        double a = 0.0, b = 0.0;
        if (!number(given, a) || !number(stored, b) || a == b)
            return {};
        return "the planner would read it as " + stored + " (expected " +
               (std::floor(a) == a ? "a value in its range" : "an integer") + ")";
    }
}  // namespace

cirrt::PlannerSetup cirrt::makePlannerSetup(const Problem &problem, const PlannerEntry &entry)
{
    const auto where = [&](int line)
    {
        // a parameter given in code (the Python package) has no line
        return problem.source + (line > 0 ? ": line " + std::to_string(line) : std::string()) + ": planner '" +
               entry.type + "'";
    };
    std::string full;
    try
    {
        full = cirrt::resolvePlannerName(entry.type);
    }
    catch (const ompl::Exception &e)
    {
        throw ompl::Exception(where(entry.line) + ": " + e.what());
    }
    PlannerSetup r{full, cirrt::makeProblemSetup(problem), nullptr, nullptr, nullptr, ""};
    r.si = cirrt::isControlPlanner(full) ? cirrt::makeControlSpaceInformation(r.setup, problem) : r.setup.si;
    r.pdef = cirrt::makeGoalRegionProblemDefinition(r.si, problem, problem.goalThreshold);
    r.planner = cirrt::allocatePlanner(full, r.si);
    // the problem's contact time tolerance is CIRRTstar's (an entry's parameter may still override it)
    if (auto *ours = dynamic_cast<cirrt::CIRRTstar *>(r.planner.get()))
        ours->setContactTimeTolerance(problem.contactTimeTolerance);
    for (const PlannerParameter &parameter : entry.parameters)
    {
        const std::string &key = parameter.name, &value = parameter.value;
        const int line = parameter.line;
        std::string why;
        try
        {
            if (!r.planner->params().hasParam(key))
            {
                std::vector<std::string> names;
                r.planner->params().getParamNames(names);
                std::string known;
                for (const auto &n : names)
                    known += (known.empty() ? "" : ", ") + n;
                why = "unknown parameter (" + r.planner->getName() + " has: " + known + ")";
            }
            else if (r.planner->params()[key].getRangeSuggestion() == "0,1" && value != "0" && value != "1" &&
                     value != "true" && value != "false")
                why = "expected 0 or 1 (or true or false)";  // OMPL would read anything else as true
            else if (WarningCapture capture; !r.planner->params().setParam(key, value))
            {
                why = capture.reason();  // our setters' std::invalid_argument, which OMPL logs
                // a value OMPL converted into another (a negative one into an unsigned parameter): say what it read
                const std::size_t got = why.rfind(", got ");
                if (got != std::string::npos && !readBackDiffers(value, why.substr(got + 6)).empty())
                    why = "the planner would read it as " + why.substr(got + 6) + ": " + why.substr(0, got);
            }
            else
                why = readBackDiffers(value, r.planner->params()[key].getValue());
        }
        catch (const std::exception &e)  // OMPL's conversion errors (std::runtime_error)
        {
            why = e.what();
        }
        if (!why.empty())
            throw ompl::Exception(where(line) + ": parameter '" + key + "' = '" + value + "': " + why);
    }
    if (!entry.name.empty())
        r.planner->setName(entry.name);
    else if (cirrt::isControlPlanner(full))
        r.planner->setName(r.planner->getName() + " (jerk)");  // Planner Arena drops "control_" and "geometric_"
    r.planner->setProblemDefinition(r.pdef);
    try
    {
        r.planner->setup();  // OMPL checks some parameters only here
    }
    catch (const std::exception &e)
    {
        throw ompl::Exception(where(entry.line) + ": " + e.what());
    }
    r.logName = dynamic_cast<const cirrt::CIRRTstar *>(r.planner.get()) != nullptr
                    ? r.planner->getName()
                    : (cirrt::isControlPlanner(full) ? "control_" : "geometric_") + r.planner->getName();
    return r;
}

std::vector<std::string> cirrt::checkPlannerEntries(const Problem &problem)
{
    std::vector<std::string> names;
    for (const auto &entry : problem.planners)
        names.push_back(makePlannerSetup(problem, entry).logName);
    return names;
}

cirrt::PlannerEntry cirrt::findPlannerEntry(const Problem &problem, const std::string &name)
{
    const auto lower = [](std::string text)
    {
        std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
        return text;
    };
    const std::string wanted = lower(name);
    for (const PlannerEntry &e : problem.planners)
        if (!e.name.empty() && lower(e.name) == wanted)
            return e;
    const std::string type = resolvePlannerName(wanted);
    for (const PlannerEntry &e : problem.planners)
    {
        std::string t;
        try
        {
            t = resolvePlannerName(e.type);
        }
        catch (const ompl::Exception &)
        {
            continue;  // another planner's problem; not ours to judge here
        }
        if (t == type)
            return e;
    }
    PlannerEntry entry;
    entry.type = type;
    return entry;
}

void cirrt::setPlannerParameter(PlannerEntry &entry, const std::string &name, const std::string &value)
{
    for (PlannerParameter &parameter : entry.parameters)
        if (parameter.name == name)
        {
            parameter.value = value;
            parameter.line = 0;
            return;
        }
    entry.parameters.push_back({name, value, 0});
}

void cirrt::setPlannerParameter(Problem &problem, const std::string &planner, const std::string &name,
                                const std::string &value)
{
    PlannerEntry entry = findPlannerEntry(problem, planner);
    setPlannerParameter(entry, name, value);
    for (PlannerEntry &e : problem.planners)
        if (entry.line > 0 && e.line == entry.line)
        {
            e = entry;
            return;
        }
    problem.planners.insert(problem.planners.begin(), entry);  // (found first)
}
