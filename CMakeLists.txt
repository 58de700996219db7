cmake_minimum_required(VERSION 3.16)
project(cirrt VERSION 0.1.0 LANGUAGES CXX)

# cirrt: collision-inclusive RRT* for multicopters, an OMPL plugin.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CIRRT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CIRRT_BUILD_BENCHMARKS "Build the Google Benchmark micro benchmarks" ON)
option(CIRRT_BUILD_DEMOS "Build the demos" ON)
option(BUILD_SHARED_LIBS "Build cirrt as a shared library" ON)
option(CIRRT_BUILD_SIM "Build cirrt::sim, plans flown in MuJoCo (needs libmujoco-dev)" ON)
option(CIRRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CIRRT_SANITIZE_THREAD "Build with ThreadSanitizer (the tsan preset: CIRRTstar's threads)" OFF)
option(CIRRT_BUILD_TOOLS "Build the command-line tools (cirrt_plan, cirrt_benchmark, ...)" ON)
option(CIRRT_VIEWER "Build the tools with the interactive viewer (--html; downloads three.js from npm once)" ON)
option(CIRRT_BUILD_PYTHON "Build the Python module cirrt._cirrt (needs nanobind; pip install . turns it on)" OFF)

include(GNUInstallDirs)
# Installed binaries (the libraries, the tools, the Python module) find the libraries they linked outside the system
# directories where the build found them: an OMPL in /opt/ompl-2.0.2, say, needs no LD_LIBRARY_PATH. (System
# directories are left out.)
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# OMPL 1.5.2 (Debian's libompl-dev) exports variables only, no imported target.
find_package(ompl REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.6 REQUIRED)
# OctoMap worlds (.bt/.ot): Debian's liboctomap-dev, which FCL's package pulls in as well
find_package(octomap REQUIRED)
# world files: libyaml's event parser (Debian's libyaml-dev; yaml-cpp's node tree was 7x slower and 10x larger on
# worlds of 10^5 obstacles)
find_path(LIBYAML_INCLUDE_DIR yaml.h)
find_library(LIBYAML_LIBRARY yaml)
if(NOT LIBYAML_INCLUDE_DIR OR NOT LIBYAML_LIBRARY)
    message(FATAL_ERROR "cirrt needs libyaml: run scripts/install-deps.sh (libyaml-dev)")
endif()
find_package(Qhull REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # crc32() of the world files plan files name (io/PlanFile)

set(CIRRT_WARNINGS -Wall -Wextra -Wpedantic)
if(CIRRT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(CIRRT_SANITIZE_THREAD)
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
endif()

add_library(cirrt
    src/primitive/Format.cpp
    src/primitive/MinimumJerkPrimitive.cpp
    src/primitive/InputFeasibilityChecker.cpp
    src/primitive/PolynomialRoots.cpp
    src/primitive/MinimumJerkCostBound.cpp
    src/primitive/ReachabilityTest.cpp
    src/spaces/MulticopterStateSpace.cpp
    src/spaces/TrajectoryDurationObjective.cpp
    src/spaces/MulticopterGoalRegion.cpp
    src/spaces/TripleIntegratorPropagator.cpp
    src/collision/RestitutionCollisionModel.cpp
    src/collision/ConvexObstacle.cpp
    src/collision/BoxTree.cpp
    src/collision/ObstacleNames.cpp
    src/collision/World.cpp
    src/collision/WorldFile.cpp
    src/collision/OctomapObstacles.cpp
    src/collision/YamlTree.cpp
    src/collision/RapidCollisionDetector.cpp
    src/collision/MulticopterMotionValidator.cpp
    src/collision/MulticopterStateValidityChecker.cpp
    src/planners/MulticopterTrajectory.cpp
    src/planners/TrajectorySampleGrid.cpp
    src/planners/NeighbourIndex.cpp
    src/planners/LinearNeighbourScan.cpp
    src/planners/IndexedNeighbourSearch.cpp
    src/planners/TimeBounds.cpp
    src/planners/NodeSampler.cpp
    src/planners/JerkProfileRefiner.cpp
    src/planners/TrajectoryRefiner.cpp
    src/planners/ThreadTeam.cpp
    src/planners/PlannerTeam.cpp
    src/planners/IncumbentRefiner.cpp
    src/planners/CIRRTstarSettings.cpp
    src/planners/GoalSpecification.cpp
    src/planners/CIRRTstarPlannerData.cpp
    src/planners/CIRRTstar.cpp
    src/io/ProblemFileEntries.cpp
    src/io/PlannerSection.cpp
    src/io/ProblemFile.cpp
    src/io/TrajectoryJson.cpp
    src/io/PlanFile.cpp
    src/io/TrajectoryCsv.cpp
    src/io/ViewerScene.cpp
    src/io/ViewerPage.cpp
    src/setup/ProblemSetup.cpp
    src/setup/ControlSetup.cpp
    src/setup/PlannerRegistry.cpp
    src/setup/PlannerSetup.cpp
    src/setup/PlanningRun.cpp
    src/benchmark/PathFigures.cpp
    src/benchmark/BenchmarkRun.cpp
    src/benchmark/BenchmarkRunJson.cpp
    src/benchmark/MulticopterBenchmark.cpp
)
add_library(cirrt::cirrt ALIAS cirrt)
target_include_directories(cirrt
    PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
)
# OMPL's headers are included as system headers so that their own warnings stay out of our -Wall build.
target_include_directories(cirrt SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_include_directories(cirrt SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${LIBYAML_INCLUDE_DIR})
target_link_libraries(cirrt PRIVATE ${OCTOMAP_LIBRARIES} ZLIB::ZLIB)
target_link_libraries(cirrt PUBLIC ${OMPL_LIBRARIES} Eigen3::Eigen fcl nlohmann_json::nlohmann_json
                            PRIVATE ${LIBYAML_LIBRARY} Qhull::qhull_r Boost::program_options Threads::Threads)
# errno is never read; without this every sqrt is followed by a branch to the libm call that sets it.
target_compile_options(cirrt PRIVATE ${CIRRT_WARNINGS} -fno-math-errno)
set_source_files_properties(src/io/ViewerPage.cpp PROPERTIES COMPILE_DEFINITIONS CIRRT_VERSION_TEXT="${PROJECT_VERSION}")
set_target_properties(cirrt PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    POSITION_INDEPENDENT_CODE ON
    EXPORT_NAME cirrt)

# cirrt::sim, the top layer: plans flown in MuJoCo (Debian's libmujoco-dev, 2.2.2), in a library of its own so
# that planning never needs MuJoCo. MuJoCo's CMake config (mujoco::mujoco) calls find_dependency(OpenGL) for its
# renderer, which cirrt does not use, so the header and library are found directly.
if(CIRRT_BUILD_SIM)
    find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
    find_library(MUJOCO_LIBRARY mujoco)
    if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
        message(FATAL_ERROR "cirrt::sim needs MuJoCo: run scripts/install-deps.sh (libmujoco-dev), "
                            "or configure with -DCIRRT_BUILD_SIM=OFF")
    endif()
    add_library(cirrt_sim
        src/sim/VehicleParameters.cpp
        src/sim/ContactParameters.cpp
        src/sim/SimulationModel.cpp
        src/sim/ContactCalibration.cpp
        src/sim/FlatOutputs.cpp
        src/sim/TrackingController.cpp
        src/sim/PlanReference.cpp
        src/sim/ImpactSensor.cpp
        src/sim/Replanner.cpp
        src/sim/TrajectorySimulator.cpp
        src/sim/SimulationOutput.cpp
        src/sim/FlightVideo.cpp
    )
    add_library(cirrt::sim ALIAS cirrt_sim)
    target_include_directories(cirrt_sim SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
    target_link_libraries(cirrt_sim PUBLIC cirrt ${MUJOCO_LIBRARY})
    # flight videos (FlightVideo.cpp): MuJoCo's renderer in an EGL context without a display (Debian's libegl-dev;
    # Mesa's libegl-mesa0 and libgl1-mesa-dri render it in software)
    find_package(OpenGL REQUIRED COMPONENTS EGL)
    target_link_libraries(cirrt_sim PRIVATE OpenGL::EGL)
    target_compile_options(cirrt_sim PRIVATE ${CIRRT_WARNINGS} -fno-math-errno)
    set_target_properties(cirrt_sim PROPERTIES
        VERSION ${PROJECT_VERSION}
        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
        POSITION_INDEPENDENT_CODE ON
        EXPORT_NAME sim)
endif()

if(CIRRT_BUILD_TESTS)
    enable_testing()
    include(cmake/CirrtTesting.cmake)  # run_and_check and cirrt_bad_input_tests() for the command-line tests
    add_subdirectory(tests)
endif()

if(CIRRT_BUILD_TOOLS)
    # Installed executables find the installed library relative to themselves ($ORIGIN/../lib), so that a prefix can
    # be moved and needs no LD_LIBRARY_PATH.
    file(RELATIVE_PATH CIRRT_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
    set(CMAKE_INSTALL_RPATH "$ORIGIN/${CIRRT_BIN_TO_LIB}")
    if(CIRRT_VIEWER)
        include(cmake/Viewer.cmake)
    endif()
    add_subdirectory(tools)
    # cirrt_plan --plot runs demos/plot_plan.py: installed beside the tools' data, found relative to the executable.
    install(FILES demos/plot_plan.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cirrt)
    install(FILES python/cirrt/plotting.py python/cirrt/worldfile.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cirrt)
    file(RELATIVE_PATH CIRRT_BIN_TO_DATA ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR})
    target_compile_definitions(cirrt_plan PRIVATE CIRRT_INSTALLED_PLOT_SCRIPT="${CIRRT_BIN_TO_DATA}/cirrt/plot_plan.py")
    # --html: the viewer's files, installed beside the tools' data, else the build tree's (cmake/Viewer.cmake)
    if(CIRRT_VIEWER)
        foreach(tool cirrt_plan cirrt_simulate)
            if(TARGET ${tool})
                target_compile_definitions(${tool} PRIVATE CIRRT_VIEWER_DIR="${CIRRT_VIEWER_BUILD_DIR}"
                                           CIRRT_INSTALLED_VIEWER_DIR="${CIRRT_BIN_TO_DATA}/cirrt/viewer")
            endif()
        endforeach()
    endif()
    if(TARGET cirrt_simulate)
        # cirrt_simulate --plot runs demos/plot_simulation.py, which imports plot_plan.py from its own folder
        install(FILES demos/plot_simulation.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cirrt)
        install(TARGETS cirrt_simulate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
        target_compile_definitions(cirrt_simulate PRIVATE
            CIRRT_INSTALLED_SIM_PLOT_SCRIPT="${CIRRT_BIN_TO_DATA}/cirrt/plot_simulation.py")
    endif()
endif()

if(CIRRT_BUILD_DEMOS)
    add_subdirectory(demos)
endif()

# The Python package (python/): the nanobind module linked with this library, installed as component "python"
if(CIRRT_BUILD_PYTHON)
    add_subdirectory(python)
endif()

# ---- install and package config: find_package(cirrt) + cirrt::cirrt ----
include(CMakePackageConfigHelpers)
install(TARGETS cirrt EXPORT cirrtTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(CIRRT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cirrt)
install(EXPORT cirrtTargets NAMESPACE cirrt:: DESTINATION ${CIRRT_CMAKE_DIR})
# cirrt::sim in an export set of its own: find_package(cirrt COMPONENTS sim) needs it (and MuJoCo), plain
# find_package(cirrt) does not
if(TARGET cirrt_sim)
    install(TARGETS cirrt_sim EXPORT cirrtSimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(EXPORT cirrtSimTargets NAMESPACE cirrt:: DESTINATION ${CIRRT_CMAKE_DIR})
    install(DIRECTORY include/cirrt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
else()
    install(DIRECTORY include/cirrt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN sim EXCLUDE)
endif()
configure_package_config_file(cmake/cirrtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/cirrtConfig.cmake
    INSTALL_DESTINATION ${CIRRT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cirrtConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cirrtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cirrtConfigVersion.cmake
    DESTINATION ${CIRRT_CMAKE_DIR})
