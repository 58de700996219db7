// viewerPage(): the viewer template filled with title, import map of base64 assets, scene and script.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/io/ViewerPage.h"

#include "Base64.h"

#include <ompl/util/Exception.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#ifndef CIRRT_VERSION_TEXT
#define CIRRT_VERSION_TEXT ""
#endif

namespace
{
    std::string readAsset(const std::string &directory, const char *name)
    {
        const std::string path = directory + "/" + name;
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ompl::Exception("viewerPage: cannot read the viewer's file '" + path + "': " + std::strerror(errno));
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /** \e text safe inside an HTML element's text: & < > escaped. */
    std::string escapeHtml(const std::string &text)
    {
        std::string out;
        for (char c : text)
            out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
        return out;
    }
}  // namespace

std::string cirrt::viewerPage(const nlohmann::json &scene, const std::string &assets)
{
    std::string page = readAsset(assets, "viewer.html");
    const std::string viewer = readAsset(assets, "viewer.js");
    const std::string three = readAsset(assets, "three.module.min.js");
    const std::string orbit = readAsset(assets, "OrbitControls.js");
    const auto dataUrl = [](const std::string &script)
    { return "data:text/javascript;base64," + detail::base64(script.data(), script.size()); };
    const nlohmann::json importMap = {
        {"imports", {{"three", dataUrl(three)}, {"three/addons/controls/OrbitControls.js", dataUrl(orbit)}}}};
    // JSON in a script element: no '<' at all (it occurs only in strings, written \u003c: the same JSON), so that
    // neither "</script" nor "<!--" can end or change the element
    const std::string dumped = scene.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    std::string sceneText;
    sceneText.reserve(dumped.size());
    for (char c : dumped)
        if (c == '<')
            sceneText += "\\u003c";
        else
            sceneText += c;
    // the template's places, found in the template alone (a value may contain a place's name)
    const std::pair<const char *, std::string> values[] = {
        {"@CIRRT_VERSION@", CIRRT_VERSION_TEXT},
        {"@TITLE@", escapeHtml(scene.value("title", std::string("cirrt plan")))},
        {"@IMPORTMAP@", importMap.dump()},
        {"@SCENE@", sceneText},
        {"@VIEWER@", viewer}};
    std::string out;
    std::size_t from = 0;
    for (const auto &[place, value] : values)
    {
        const std::size_t at = page.find(place, from);
        if (at == std::string::npos)
            throw ompl::Exception("viewerPage: '" + assets + "/viewer.html' has no " + place + " (after byte " +
                                  std::to_string(from) + ")");
        out.append(page, from, at - from).append(value);
        from = at + std::strlen(place);
    }
    out.append(page, from, std::string::npos);
    return out;
}

void cirrt::writeViewerPage(const nlohmann::json &scene, const std::string &assets, const std::string &path)
{
    const std::string page = viewerPage(scene, assets);
    std::ofstream file(path, std::ios::binary);
    if (!file)
        throw ompl::Exception("writeViewerPage: cannot open '" + path + "' for writing: " + std::strerror(errno));
    file << page;
    file.close();
    if (!file)
        throw ompl::Exception("writeViewerPage: cannot write '" + path + "'");
}
