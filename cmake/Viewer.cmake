# The interactive viewer's files (cirrt_plan --html, cirrt_simulate --html): viewer.html and viewer.js from
# tools/viewer/, and three.js with its OrbitControls from the npm package "three" (MIT License), laid out in
# ${CIRRT_VIEWER_BUILD_DIR} for the build tree's tools and installed to share/cirrt/viewer/. The package's
# tarball is downloaded once (checked by its SHA-512) into the build tree; give CIRRT_THREEJS_ARCHIVE for a build
# without network, or CIRRT_VIEWER=OFF to build the tools without --html.
set(CIRRT_THREEJS_VERSION 0.170.0)
set(CIRRT_THREEJS_SHA512
    1502be2c4a587347c10fe27c83aa12132c8dce3a7e43b2acd42e7af1659aa0c44b5be4e434d5a67a759e1a0263575d3919dfa9ff6aa5d5972362f3623d9061b9)
set(CIRRT_THREEJS_ARCHIVE "" CACHE FILEPATH
    "three-${CIRRT_THREEJS_VERSION}.tgz (npm) for the viewer; empty: downloaded from registry.npmjs.org")
set(CIRRT_VIEWER_BUILD_DIR ${CMAKE_BINARY_DIR}/viewer)

set(archive ${CIRRT_THREEJS_ARCHIVE})
if(NOT archive)
    set(archive ${CMAKE_BINARY_DIR}/_deps/three-${CIRRT_THREEJS_VERSION}.tgz)
    if(NOT EXISTS ${archive})
        set(url https://registry.npmjs.org/three/-/three-${CIRRT_THREEJS_VERSION}.tgz)
        message(STATUS "Downloading three.js ${CIRRT_THREEJS_VERSION} for the viewer: ${url}")
        file(DOWNLOAD ${url} ${archive}.part STATUS status EXPECTED_HASH SHA512=${CIRRT_THREEJS_SHA512})
        list(GET status 0 code)
        if(NOT code EQUAL 0)
            file(REMOVE ${archive}.part)
            list(GET status 1 why)
            message(FATAL_ERROR "cirrt's viewer needs three.js ${CIRRT_THREEJS_VERSION}: downloading ${url} failed "
                                "(${why}). Give the npm tarball with -DCIRRT_THREEJS_ARCHIVE=/path/to/three-"
                                "${CIRRT_THREEJS_VERSION}.tgz, or build the tools without --html: -DCIRRT_VIEWER=OFF")
        endif()
        file(RENAME ${archive}.part ${archive})
    endif()
endif()
file(SHA512 ${archive} actual)
if(NOT actual STREQUAL CIRRT_THREEJS_SHA512)
    message(FATAL_ERROR "${archive} is not three.js ${CIRRT_THREEJS_VERSION} from npm (its SHA-512 differs)")
endif()
set(unpacked ${CMAKE_BINARY_DIR}/_deps/three-${CIRRT_THREEJS_VERSION})
if(NOT EXISTS ${unpacked}/package/build/three.module.min.js)
    # (cmake -E tar: file(ARCHIVE_EXTRACT) needs CMake 3.18, this project 3.16)
    file(MAKE_DIRECTORY ${unpacked})
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${archive} package/build/three.module.min.js
                            package/examples/jsm/controls/OrbitControls.js package/LICENSE
                    WORKING_DIRECTORY ${unpacked} RESULT_VARIABLE untar)
    if(NOT untar EQUAL 0)
        message(FATAL_ERROR "cannot unpack ${archive} (${untar})")
    endif()
endif()
configure_file(${unpacked}/package/build/three.module.min.js ${CIRRT_VIEWER_BUILD_DIR}/three.module.min.js COPYONLY)
configure_file(${unpacked}/package/examples/jsm/controls/OrbitControls.js ${CIRRT_VIEWER_BUILD_DIR}/OrbitControls.js
               COPYONLY)
configure_file(${unpacked}/package/LICENSE ${CIRRT_VIEWER_BUILD_DIR}/THREEJS-LICENSE COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/tools/viewer/viewer.html ${CIRRT_VIEWER_BUILD_DIR}/viewer.html COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/tools/viewer/viewer.js ${CIRRT_VIEWER_BUILD_DIR}/viewer.js COPYONLY)
install(DIRECTORY ${CIRRT_VIEWER_BUILD_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cirrt/viewer)
