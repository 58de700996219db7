// viewerPage() and writeViewerPage(): the interactive viewer as one self-contained HTML page.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_IO_VIEWER_PAGE_
#define CIRRT_IO_VIEWER_PAGE_

#include <nlohmann/json.hpp>

#include <string>

namespace cirrt
{
    /** \brief The interactive viewer as one self-contained HTML page: the scene of viewerScene(), the viewer
        (viewer.js) and three.js with its OrbitControls, all in the file, so that it opens without a network.

        \e assets is the directory of the viewer's files, as the build and the installation lay them out
        (share/cirrt/viewer/): viewer.html (the page, with the places @CIRRT_VERSION@, @TITLE@, @IMPORTMAP@,
        @SCENE@ and @VIEWER@, in this order), viewer.js, three.module.min.js and OrbitControls.js. three.js and
        OrbitControls go into the page's import map as base64 data URLs; the scene as JSON in a script element,
        every '<' written \\u003c.
        \throws ompl::Exception naming the file when an asset cannot be read. */
    std::string viewerPage(const nlohmann::json &scene, const std::string &assets);

    /** \brief viewerPage() written to \e path. \throws ompl::Exception naming the path if it cannot be written. */
    void writeViewerPage(const nlohmann::json &scene, const std::string &assets, const std::string &path);
}  // namespace cirrt

#endif
