// cirrt::detail::base64(): base64 (RFC 4648, padded) for the viewer page and scene.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SRC_IO_BASE64_
#define CIRRT_SRC_IO_BASE64_

#include <cstddef>
#include <cstdint>
#include <string>

// Base64 (RFC 4648, with padding) of the viewer's packed arrays and scripts: private to src/io/. A dozen lines,
// written here because none of the project's libraries offers it as a public API (Boost's is in a detail
// namespace).
namespace cirrt::detail
{
    inline std::string base64(const void *data, std::size_t size)
    {
        static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const auto *bytes = static_cast<const std::uint8_t *>(data);
        std::string out;
        out.reserve((size + 2) / 3 * 4);
        std::size_t i = 0;
        for (; i + 2 < size; i += 3)
        {
            const std::uint32_t v = (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8) | bytes[i + 2];
            out += alphabet[v >> 18];
            out += alphabet[(v >> 12) & 63];
            out += alphabet[(v >> 6) & 63];
            out += alphabet[v & 63];
        }
        if (i < size)
        {
            const bool two = i + 1 < size;
            const std::uint32_t v = (std::uint32_t(bytes[i]) << 16) | (two ? std::uint32_t(bytes[i + 1]) << 8 : 0u);
            out += alphabet[v >> 18];
            out += alphabet[(v >> 12) & 63];
            out += two ? alphabet[(v >> 6) & 63] : '=';
            out += '=';
        }
        return out;
    }
}  // namespace cirrt::detail

#endif
