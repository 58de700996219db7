find_package(GTest REQUIRED)
include(GoogleTest)

set(CIRRT_TEST_SOURCES
    test_minimum_jerk_primitive.cpp
    test_input_feasibility.cpp
    test_polynomial_roots.cpp
    test_multicopter_state_space.cpp
    test_restitution_collision_model.cpp
    test_world.cpp
    test_compact_boxes.cpp
    test_octomap.cpp
    test_rapid_collision_detector.cpp
    test_validators.cpp
    test_contact_rules.cpp
    test_trajectory.cpp
    test_problem_file.cpp
    test_trajectory_io.cpp
    test_cirrtstar.cpp
    test_stock_components.cpp
    test_goal_regions.cpp
    test_neighbour_index.cpp
    test_paper_mode.cpp
    test_convergence.cpp
    test_jerk_profile_refiner.cpp
    test_incumbent_refiner.cpp
    test_cirrtstar_settings.cpp
    test_planner_values.cpp
    main.cpp
)
add_executable(cirrt_tests ${CIRRT_TEST_SOURCES})
find_package(Threads REQUIRED)
target_link_libraries(cirrt_tests PRIVATE cirrt::cirrt GTest::gtest Threads::Threads ${OCTOMAP_LIBRARIES})
target_include_directories(cirrt_tests SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_options(cirrt_tests PRIVATE ${CIRRT_WARNINGS})
if(CIRRT_SANITIZE)
    # Sanitizer builds check memory and undefined behaviour, not statistics: the 10^5-case dense-sampling tests
    # (the detector's, the feasibility test's) run 2500 cases there (in full they take minutes each under ASan).
    target_compile_definitions(cirrt_tests PRIVATE CIRRT_SANITIZED_BUILD=1)
endif()
gtest_discover_tests(cirrt_tests DISCOVERY_TIMEOUT 60)

# CIRRTstar's threads, in an executable of their own so that the ThreadSanitizer build (the tsan preset) builds and
# runs only them (label "parallel")
add_executable(cirrt_parallel_tests test_parallel.cpp main.cpp)
target_link_libraries(cirrt_parallel_tests PRIVATE cirrt::cirrt GTest::gtest Threads::Threads)
target_compile_options(cirrt_parallel_tests PRIVATE ${CIRRT_WARNINGS})
gtest_discover_tests(cirrt_parallel_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS parallel)

# cirrt::sim's tests (MuJoCo), only when the library is built
if(TARGET cirrt_sim)
    add_executable(cirrt_sim_tests test_sim_model.cpp test_sim_contact.cpp test_sim_tracking.cpp main.cpp)
    target_link_libraries(cirrt_sim_tests PRIVATE cirrt::sim GTest::gtest Threads::Threads)
    target_compile_options(cirrt_sim_tests PRIVATE ${CIRRT_WARNINGS})
    gtest_discover_tests(cirrt_sim_tests DISCOVERY_TIMEOUT 60)
endif()

if(CIRRT_BUILD_BENCHMARKS)
    add_subdirectory(perf)
endif()

# The C++ first-contact results the Python package's tests compare with (tests/python; make python-test runs them)
add_executable(cirrt_first_contact_reference python/first_contact_reference.cpp)
target_link_libraries(cirrt_first_contact_reference PRIVATE cirrt::cirrt)
target_compile_options(cirrt_first_contact_reference PRIVATE ${CIRRT_WARNINGS})

# The layers of the library (CONTRIBUTING.md): no header or source includes a higher layer; the checker finds one.
add_test(NAME Layers.NoUpwardInclude COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py
                                             ${PROJECT_SOURCE_DIR})
add_test(NAME Layers.CheckerFindsAnUpwardInclude
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py --self-test)
# The planner stays readable as Alg. 1-4 (CONTRIBUTING.md): CIRRTstar.cpp, the class's data members and the functions
# of src/planners/ within their sizes; the checker finds an excess.
add_test(NAME Layers.PlannerWithinItsSizes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_planner_size.py ${PROJECT_SOURCE_DIR})
add_test(NAME Layers.SizeCheckerFindsAnExcess
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_planner_size.py --self-test)
set_tests_properties(Layers.NoUpwardInclude Layers.CheckerFindsAnUpwardInclude Layers.PlannerWithinItsSizes
                     Layers.SizeCheckerFindsAnExcess PROPERTIES LABELS layering)

# An outside project links the installed cirrt::cirrt (not with sanitizers: their runtime is not exported).
if(NOT CIRRT_SANITIZE)
    add_test(NAME ConsumerProject.FindPackageAndLink
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/consumer
                ${ompl_DIR} ${ompl_VERSION})
    # The installed tools run from a scratch prefix, with no LD_LIBRARY_PATH (their run path finds the library).
    add_test(NAME InstalledTools.RunFromAPrefix
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/run_installed_tools.sh ${CMAKE_BINARY_DIR}
                ${CMAKE_BINARY_DIR}/installed ${PROJECT_SOURCE_DIR}/benchmark_configs)
endif()
if(TARGET cirrt_benchmark)  # (the tsan preset builds no tools)
    add_subdirectory(integration)
endif()

# The Debian packages of every file this build used (headers, libraries, tools, CMake files) are installed by
# scripts/install-deps.sh, listed or through their dependencies, so that a fresh machine builds; the checker finds
# a package the script misses. (Skipped without dpkg: not a Debian system.)
add_test(NAME InstallDeps.EveryPackageTheBuildFoundIsInstalledByTheScript
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install_deps.py ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/scripts/install-deps.sh)
add_test(NAME InstallDeps.CheckerFindsAMissingPackage
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install_deps.py --self-test
                 ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/scripts/install-deps.sh)
set_tests_properties(InstallDeps.EveryPackageTheBuildFoundIsInstalledByTheScript InstallDeps.CheckerFindsAMissingPackage
                     PROPERTIES LABELS install SKIP_RETURN_CODE 77)
