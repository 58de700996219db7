// cirrt::yaml::Document, Node and Entry: the read-only YAML tree the world files are read with.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

// A read-only YAML document tree for the world files (private to src/collision): libyaml's events (Debian's
// libyaml-dev) into one compact array of nodes in pre-order. yaml-cpp's node tree took 2.9 s and 600 MB for a
// world of 10^5 boxes; libyaml's parser reads it in 0.4 s, and this tree keeps about 60 bytes a node.

#ifndef CIRRT_SRC_COLLISION_YAML_TREE_
#define CIRRT_SRC_COLLISION_YAML_TREE_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cirrt::yaml
{
    /** \brief A YAML syntax error: the line (1-based) and libyaml's description. */
    struct SyntaxError : std::runtime_error
    {
        SyntaxError(std::size_t line, const std::string &what) : std::runtime_error(what), line(line)
        {
        }
        std::size_t line;
    };

    class Document;
    struct Entry;

    /** \brief A node of a Document, or an undefined one (a missing key or index): cheap to copy. */
    class Node
    {
    public:
        Node() = default;

        bool IsDefined() const
        {
            return doc_ != nullptr;
        }
        bool IsNull() const;
        bool IsScalar() const;
        bool IsSequence() const;
        bool IsMap() const;
        /** \brief The scalar's text (empty for others). */
        std::string Scalar() const;
        /** \brief The scalar's text, without a copy (valid as long as the document). */
        std::string_view ScalarView() const;
        /** \brief Children of a sequence, entries of a map; 0 otherwise. */
        std::size_t size() const;
        /** \brief The i-th element of a sequence (linear in i: iterate with children() over long ones). */
        Node operator[](std::size_t i) const;
        Node operator[](int i) const
        {
            return (*this)[static_cast<std::size_t>(i)];
        }
        /** \brief The value of the first entry with this key in a map (undefined if none or not a map). */
        Node operator[](std::string_view key) const;
        Node operator[](const std::string &key) const
        {
            return (*this)[std::string_view(key)];
        }
        Node operator[](const char *key) const
        {
            return (*this)[std::string_view(key)];
        }

        /** \brief Call \e visit(key, value) for each entry of a map, in order (nothing for other nodes), without
            allocating. */
        template <typename Visit>
        void forEachEntry(Visit &&visit) const;

        /** \brief The elements of a sequence (or a map's keys and values alternating), and the entries of a map
            as key, value pairs, in order. */
        std::vector<Node> children() const;
        std::vector<Entry> entries() const;

    private:
        friend class Document;
        Node(const Document *doc, std::size_t index) : doc_(doc), index_(index)
        {
        }
        const Document *doc_{nullptr};
        std::size_t index_{0};
    };

    /** \brief A map entry. */
    struct Entry
    {
        Node first, second;
    };

    /** \brief A parsed YAML document (the first of the stream; an empty stream is a null document). */
    class Document
    {
    public:
        /** \throws SyntaxError for text that is not YAML (or holds an alias of an unknown anchor). */
        explicit Document(const std::string &text);

        Node root() const
        {
            return Node(this, 0);
        }

    private:
        friend class Node;
        enum class Kind : unsigned char
        {
            Null,
            Scalar,
            Sequence,
            Map
        };
        struct Item
        {
            Kind kind;
            /** One past the last node of this node's subtree. */
            std::uint32_t end;
            /** Direct children (map: keys and values). */
            std::uint32_t count;
            /** A scalar's text: texts_[offset, offset + length). */
            std::uint32_t offset, length;
        };
        std::vector<Item> items_;
        std::string texts_;
    };

    template <typename Visit>
    void Node::forEachEntry(Visit &&visit) const
    {
        if (!IsMap())
            return;
        const auto &items = doc_->items_;
        std::size_t at = index_ + 1;
        for (std::size_t k = 0; k + 1 < items[index_].count; k += 2)
        {
            const std::size_t value = items[at].end;
            visit(Node(doc_, at), Node(doc_, value));
            at = items[value].end;
        }
    }
}  // namespace cirrt::yaml

#endif
