# The README's cluster and Planner Arena commands, run for real on this machine (Debian's Slurm, MUNGE and
# Chromium, from scripts/install-deps.sh; Planner Arena from build/plannerarena, which `make test` installs).
# Alone: `ctest --preset release -L cluster` and `ctest --preset release -L arena`.
set(integration ${CMAKE_CURRENT_SOURCE_DIR})
set(tiny_config ${PROJECT_SOURCE_DIR}/tests/data/tiny_benchmark.cfg)

# A one-node Slurm cluster (munged, slurmctld, slurmd started by the test) runs the documented array job and
# merge job of benchmark_configs/README.md on the tiny config; the merged database holds every run exactly once.
add_test(NAME Slurm.ArrayJobAndMergeHoldEveryRunOnce
    COMMAND /usr/bin/python3 ${integration}/slurm_cluster_test.py $<TARGET_FILE:cirrt_benchmark>
            ${PROJECT_SOURCE_DIR}/benchmark_configs/README.md ${tiny_config})
set_tests_properties(Slurm.ArrayJobAndMergeHoldEveryRunOnce PROPERTIES LABELS cluster TIMEOUT 180
    ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

# Planner Arena serves a database of the tiny config; headless Chromium's rendered page lists our planners.
add_test(NAME PlannerArena.PageListsOurPlanners
    COMMAND /usr/bin/python3 ${integration}/planner_arena_page_test.py $<TARGET_FILE:cirrt_benchmark> ${tiny_config}
            ${PROJECT_SOURCE_DIR}/build/plannerarena)
set_tests_properties(PlannerArena.PageListsOurPlanners PROPERTIES LABELS arena TIMEOUT 180
    ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
