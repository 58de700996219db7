// ObstacleNames: the name of an index and the indices a name may stand for.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/collision/ObstacleNames.h"

#include <algorithm>
#include <cstdlib>

namespace
{
    /** The number \e text stands for, if it is a plain decimal (no sign, no leading zeros but "0"). */
    bool decimal(const std::string &text, std::size_t &value)
    {
        if (text.empty() || text.size() > 19 || (text.size() > 1 && text[0] == '0') ||
            !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return false;
        value = std::strtoull(text.c_str(), nullptr, 10);
        return true;
    }

    /** The k of a name <prefix>_<k>. */
    bool numberAfter(const std::string &name, const std::string &prefix, std::size_t &k)
    {
        return name.size() > prefix.size() + 1 && name.compare(0, prefix.size(), prefix) == 0 &&
               name[prefix.size()] == '_' && decimal(name.substr(prefix.size() + 1), k);
    }
}  // namespace

void cirrt::ObstacleNames::addRange(std::size_t first, std::size_t count, std::string prefix)
{
    if (count > 0)
        ranges_.push_back({first, count, std::move(prefix), true});
}

void cirrt::ObstacleNames::addName(std::size_t index, std::string name)
{
    ranges_.push_back({index, 1, std::move(name), false});
}

const cirrt::ObstacleNames::Range *cirrt::ObstacleNames::find(std::size_t index) const
{
    auto it = std::upper_bound(ranges_.begin(), ranges_.end(), index,
                               [](std::size_t i, const Range &r) { return i < r.first; });
    if (it == ranges_.begin())
        return nullptr;
    --it;
    return index < it->first + it->count ? &*it : nullptr;
}

std::string cirrt::ObstacleNames::name(std::size_t index) const
{
    const Range *r = find(index);
    if (r == nullptr)
        return "obstacle_" + std::to_string(index);
    return r->numbered ? r->prefix + "_" + std::to_string(index - r->first) : r->prefix;
}

void cirrt::ObstacleNames::candidates(const std::string &name, std::vector<std::size_t> &out) const
{
    std::size_t k = 0;
    if (numberAfter(name, "obstacle", k))
        out.push_back(k);
    for (const Range &r : ranges_)
        if (r.numbered ? numberAfter(name, r.prefix, k) && k < r.count : r.prefix == name)
            out.push_back(r.first + (r.numbered ? k : 0));
}
