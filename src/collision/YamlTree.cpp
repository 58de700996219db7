// cirrt::yaml::Document built from libyaml's events (aliases copied), and Node's accessors.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "YamlTree.h"

#include <yaml.h>

#include <limits>
#include <map>

namespace
{
    /** libyaml's parser and event, freed on every path. */
    struct Parser
    {
        yaml_parser_t parser{};
        Parser(const std::string &text)
        {
            yaml_parser_initialize(&parser);
            yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char *>(text.data()), text.size());
        }
        ~Parser()
        {
            yaml_parser_delete(&parser);
        }
        Parser(const Parser &) = delete;
        Parser &operator=(const Parser &) = delete;
    };

    struct Event
    {
        yaml_event_t event{};
        ~Event()
        {
            yaml_event_delete(&event);
        }
    };

    /** A node index or text offset: world files up to 4 GiB and 4 x 10^9 nodes. */
    std::uint32_t index(std::size_t value)
    {
        if (value > std::numeric_limits<std::uint32_t>::max())
            throw cirrt::yaml::SyntaxError(0, "the document is too large (more than 4 x 10^9 nodes or 4 GiB)");
        return static_cast<std::uint32_t>(value);
    }

    bool isNullScalar(const yaml_event_t &e)
    {
        if (e.data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
            return false;
        const std::string_view v(reinterpret_cast<const char *>(e.data.scalar.value), e.data.scalar.length);
        return v.empty() || v == "~" || v == "null" || v == "Null" || v == "NULL";
    }
}  // namespace

cirrt::yaml::Document::Document(const std::string &text)
{
    Parser p(text);
    items_.reserve(text.size() / 4);  // at most a node every 4 characters in world files (untouched pages cost nothing)
    texts_.reserve(text.size() / 2);
    std::vector<std::size_t> open;  // containers being filled
    std::map<std::string, std::size_t> anchors;
    bool done = false;
    const auto addChild = [&]
    {
        if (!open.empty())
            ++items_[open.back()].count;
    };
    while (!done)
    {
        Event e;
        if (!yaml_parser_parse(&p.parser, &e.event))
            throw SyntaxError(p.parser.problem_mark.line + 1,
                              std::string(p.parser.problem ? p.parser.problem : "malformed YAML") +
                                  (p.parser.context ? std::string(" ") + p.parser.context : std::string()));
        const yaml_event_t &ev = e.event;
        switch (ev.type)
        {
            case YAML_STREAM_END_EVENT:
            case YAML_DOCUMENT_END_EVENT:  // the first document only
                done = true;
                break;
            case YAML_SCALAR_EVENT:
            {
                addChild();
                Item item{isNullScalar(ev) ? Kind::Null : Kind::Scalar, index(items_.size() + 1), 0,
                          index(texts_.size()), index(ev.data.scalar.length)};
                texts_.append(reinterpret_cast<const char *>(ev.data.scalar.value), ev.data.scalar.length);
                if (ev.data.scalar.anchor)
                    anchors[reinterpret_cast<const char *>(ev.data.scalar.anchor)] = items_.size();
                items_.push_back(item);
                break;
            }
            case YAML_SEQUENCE_START_EVENT:
            case YAML_MAPPING_START_EVENT:
            {
                addChild();
                const bool map = ev.type == YAML_MAPPING_START_EVENT;
                const yaml_char_t *anchor = map ? ev.data.mapping_start.anchor : ev.data.sequence_start.anchor;
                if (anchor)
                    anchors[reinterpret_cast<const char *>(anchor)] = items_.size();
                open.push_back(items_.size());
                items_.push_back({map ? Kind::Map : Kind::Sequence, 0, 0, 0, 0});
                break;
            }
            case YAML_SEQUENCE_END_EVENT:
            case YAML_MAPPING_END_EVENT:
                items_[open.back()].end = index(items_.size());
                open.pop_back();
                break;
            case YAML_ALIAS_EVENT:
            {
                const std::string name = reinterpret_cast<const char *>(ev.data.alias.anchor);
                const auto it = anchors.find(name);
                if (it == anchors.end())
                    throw SyntaxError(ev.start_mark.line + 1, "the alias *" + name + " has no anchor");
                addChild();
                // a copy of the anchored subtree (complete by now: an alias cannot refer to an open container)
                const std::size_t from = it->second, to = items_[from].end, shift = items_.size() - from;
                for (std::size_t i = from; i < to; ++i)
                {
                    Item copy = items_[i];
                    copy.end = index(copy.end + shift);
                    items_.push_back(copy);
                }
                break;
            }
            default:
                break;
        }
    }
    if (items_.empty())
        items_.push_back({Kind::Null, 1, 0, 0, 0});
}

bool cirrt::yaml::Node::IsNull() const
{
    return doc_ != nullptr && doc_->items_[index_].kind == Document::Kind::Null;
}

bool cirrt::yaml::Node::IsScalar() const
{
    // a null is a scalar too (as in yaml-cpp: its text is what was written, e.g. "~")
    return doc_ != nullptr && (doc_->items_[index_].kind == Document::Kind::Scalar ||
                               doc_->items_[index_].kind == Document::Kind::Null);
}

bool cirrt::yaml::Node::IsSequence() const
{
    return doc_ != nullptr && doc_->items_[index_].kind == Document::Kind::Sequence;
}

bool cirrt::yaml::Node::IsMap() const
{
    return doc_ != nullptr && doc_->items_[index_].kind == Document::Kind::Map;
}

std::string cirrt::yaml::Node::Scalar() const
{
    if (!IsScalar())
        return {};
    const auto &item = doc_->items_[index_];
    return doc_->texts_.substr(item.offset, item.length);
}

std::string_view cirrt::yaml::Node::ScalarView() const
{
    if (!IsScalar())
        return {};
    const auto &item = doc_->items_[index_];
    return std::string_view(doc_->texts_).substr(item.offset, item.length);
}

std::size_t cirrt::yaml::Node::size() const
{
    if (IsSequence())
        return doc_->items_[index_].count;
    return IsMap() ? doc_->items_[index_].count / 2 : 0;
}

std::vector<cirrt::yaml::Node> cirrt::yaml::Node::children() const
{
    std::vector<Node> out;
    if (!IsSequence() && !IsMap())
        return out;
    const auto &items = doc_->items_;
    out.reserve(items[index_].count);
    for (std::size_t i = index_ + 1, k = 0; k < items[index_].count; ++k, i = items[i].end)
        out.push_back(Node(doc_, i));
    return out;
}

std::vector<cirrt::yaml::Entry> cirrt::yaml::Node::entries() const
{
    std::vector<Entry> out;
    if (!IsMap())
        return out;
    const std::vector<Node> all = children();
    for (std::size_t k = 0; k + 1 < all.size(); k += 2)
        out.push_back({all[k], all[k + 1]});
    return out;
}

cirrt::yaml::Node cirrt::yaml::Node::operator[](std::size_t i) const
{
    if (!IsSequence() || i >= size())
        return Node();
    const auto &items = doc_->items_;
    std::size_t at = index_ + 1;
    for (std::size_t k = 0; k < i; ++k)
        at = items[at].end;
    return Node(doc_, at);
}

cirrt::yaml::Node cirrt::yaml::Node::operator[](std::string_view key) const
{
    if (!IsMap())
        return Node();
    const auto &items = doc_->items_;
    std::size_t at = index_ + 1;
    for (std::size_t k = 0; k + 1 < items[index_].count; k += 2)
    {
        const std::size_t value = items[at].end;
        if (items[at].kind == Document::Kind::Scalar && items[at].length == key.size() &&
            std::string_view(doc_->texts_).substr(items[at].offset, items[at].length) == key)
            return Node(doc_, value);
        at = items[value].end;
    }
    return Node();
}
