# Command-line tools, installed with the library.
add_executable(cirrt_plan cirrt_plan.cpp)
target_link_libraries(cirrt_plan PRIVATE cirrt::cirrt)
target_compile_options(cirrt_plan PRIVATE ${CIRRT_WARNINGS})
target_compile_definitions(cirrt_plan PRIVATE CIRRT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/demos/plot_plan.py")
install(TARGETS cirrt_plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The scaling benchmark's runner (make bench-scaling).
add_executable(cirrt_scaling cirrt_scaling.cpp)
target_link_libraries(cirrt_scaling PRIVATE cirrt::cirrt)
target_compile_options(cirrt_scaling PRIVATE ${CIRRT_WARNINGS})

if(CIRRT_BUILD_TESTS)
    set(configs ${PROJECT_SOURCE_DIR}/benchmark_configs)
    set(data ${PROJECT_SOURCE_DIR}/tests/data)
    # exit status 0: solved, with every output written
    add_test(NAME CirrtPlan.SolvesTheTunnel
        COMMAND cirrt_plan ${configs}/tunnel.cfg --time 0.3 --seed 1 --json ${CMAKE_CURRENT_BINARY_DIR}/tunnel.json
                --csv ${CMAKE_CURRENT_BINARY_DIR}/tunnel.csv)
    set_tests_properties(CirrtPlan.SolvesTheTunnel PROPERTIES PASS_REGULAR_EXPRESSION "tunnel: solved planner=CIRRTstar")
    add_test(NAME CirrtPlan.CollisionExclusiveByName
        COMMAND cirrt_plan ${configs}/tunnel.cfg --planner cerrtstar --time 0.3 --seed 1)
    set_tests_properties(CirrtPlan.CollisionExclusiveByName PROPERTIES PASS_REGULAR_EXPRESSION
        "solved planner=CERRTstar .* collision_nodes=0 contacts=0")
    # two entries of one type (OMPL.app's way to configure CI and CE): the first, or the one named
    add_test(NAME CirrtPlan.FirstEntryOfAType COMMAND cirrt_plan ${data}/two_entries.cfg --time 0.2 --seed 1)
    set_tests_properties(CirrtPlan.FirstEntryOfAType PROPERTIES PASS_REGULAR_EXPRESSION
        "solved planner=CI-RRT\\* .*collision_nodes=[1-9]")
    add_test(NAME CirrtPlan.EntryByName COMMAND cirrt_plan ${data}/two_entries.cfg --planner CE-RRT* --time 0.2 --seed 1)
    set_tests_properties(CirrtPlan.EntryByName PROPERTIES PASS_REGULAR_EXPRESSION
        "planner=CE-RRT\\* .*collision_nodes=0 ")
    # a control planner's path (approximate on the tunnel) is reported with its figures, not nan
    add_test(NAME CirrtPlan.ControlPlannerFigures
        COMMAND cirrt_plan ${configs}/tunnel.cfg --planner control_sst --time 0.2 --seed 1)
    set_tests_properties(CirrtPlan.ControlPlannerFigures PROPERTIES
        PASS_REGULAR_EXPRESSION "planner=control_SST \\(jerk\\) trajectory_time=[0-9]" FAIL_REGULAR_EXPRESSION "nan")
    # the scaling runner: exit 0, one CSV row per snapshot (header once), the best trajectory checked
    add_test(NAME CirrtScaling.WritesTheCsv
        COMMAND sh -c "rm -f \"$1\" && \"$0\" \"$2\" --time 0.2 --index on --csv \"$1\" && \"$0\" \"$2\" --time 0.2 --index off --csv \"$1\" && test $(grep -c ^problem, \"$1\") -eq 1 && test $(grep -c '^tunnel,on,1,' \"$1\") -ge 10 && test $(grep -c '^tunnel,off,1,' \"$1\") -ge 10"
                $<TARGET_FILE:cirrt_scaling> ${CMAKE_CURRENT_BINARY_DIR}/scaling.csv ${configs}/tunnel.cfg)
    add_test(NAME CirrtScaling.ChecksTheTrajectory COMMAND cirrt_scaling ${configs}/tunnel.cfg --time 0.2
        --csv ${CMAKE_CURRENT_BINARY_DIR}/scaling2.csv)
    set_tests_properties(CirrtScaling.ChecksTheTrajectory PROPERTIES PASS_REGULAR_EXPRESSION "checked valid")
    add_test(NAME CirrtScaling.BadIndexExits2
        COMMAND sh -c "\"$0\" \"$@\" 2>&1; test $? -eq 2 && echo EXIT2" $<TARGET_FILE:cirrt_scaling> ${configs}/tunnel.cfg
                --csv ${CMAKE_CURRENT_BINARY_DIR}/scaling3.csv --index maybe)
    set_tests_properties(CirrtScaling.BadIndexExits2 PROPERTIES PASS_REGULAR_EXPRESSION "--index: expected on, off or default, got 'maybe'(.|\n)*EXIT2")
    # exit status 1: not solved in time
    add_test(NAME CirrtPlan.UnreachableGoalExits1
        COMMAND sh -c "\"$0\" \"$@\" >/dev/null 2>&1; test $? -eq 1" $<TARGET_FILE:cirrt_plan>
                ${data}/unreachable.cfg --time 0.2)
    # exit status 2 and a message naming the option, key or file
    foreach(case
            "missing_file|--planner|cirrtstar|/nonexistent.cfg|nonexistent.cfg"
            "unknown_planner|${configs}/tunnel.cfg|--planner|rrtconnect|unknown planner 'rrtconnect'"
            "ambiguous_planner|${configs}/tunnel.cfg|--planner|rrt|ambiguous planner name 'rrt': one of geometric_rrt, control_rrt"
            "control_planner_json|${configs}/tunnel.cfg|--planner|control_sst|--json|x.json|piecewise-constant jerk"
            "bad_time|${configs}/tunnel.cfg|--time|-1|--time"
            "bad_seed|${configs}/tunnel.cfg|--seed|x|--seed"
            "unknown_option|${configs}/tunnel.cfg|--bogus|--bogus"
            "bad_planner_value|${data}/bad_planner.cfg|goal_bias"
            "unknown_planner_parameter|${data}/unknown_param.cfg|line 11.*range.*unknown parameter"
            "huge_horizon|${data}/huge_horizon.cfg|time_horizon.*out of range"
            "huge_time|${configs}/tunnel.cfg|--time|1e10|--time"
            "tiny_csv_step|${configs}/tunnel.cfg|--csv-step|1e-300|--csv-step"
            "bad_real_parameter|${data}/bad_goal_bias.cfg|line 14: planner 'cirrtstar': parameter 'goal_bias' = 'abc'"
            "bad_bool_parameter|${data}/bad_bool.cfg|line 14: .*'prescreen' = 'maybe': expected 0 or 1"
            "directory|${data}|is a directory")
        string(REPLACE "|" ";" fields "${case}")
        list(GET fields 0 name)
        list(GET fields -1 message)
        list(REMOVE_AT fields 0 -1)
        add_test(NAME CirrtPlan.BadInputExits2_${name}
            COMMAND sh -c "\"$0\" \"$@\" 2>&1; test $? -eq 2 && echo EXIT2" $<TARGET_FILE:cirrt_plan> ${fields})
        set_tests_properties(CirrtPlan.BadInputExits2_${name} PROPERTIES
            PASS_REGULAR_EXPRESSION "${message}(.|\n)*EXIT2")
    endforeach()
endif()

if(CIRRT_BUILD_TESTS)
    # the picture: cirrt_plan runs demos/plot_plan.py with Debian's python3 on the plan it wrote
    add_test(NAME CirrtPlan.PlotsTheTunnel
        COMMAND sh -c "\"$0\" \"$@\" && test -s \"$5\"" $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --time 0.1
                --plot ${CMAKE_CURRENT_BINARY_DIR}/tunnel.png --seed 2)
    add_test(NAME PlotPlan.BadInputExits2
        COMMAND sh -c "/usr/bin/python3 \"$0\" /tmp/never.png /nonexistent.json 2>&1; test $? -eq 2 && echo EXIT2"
                ${PROJECT_SOURCE_DIR}/demos/plot_plan.py)
    set_tests_properties(PlotPlan.BadInputExits2 PROPERTIES PASS_REGULAR_EXPRESSION "nonexistent.json(.|\n)*EXIT2")
endif()

add_executable(cirrt_benchmark cirrt_benchmark.cpp benchmark/Options.cpp benchmark/RunPlan.cpp benchmark/Workers.cpp
    benchmark/Logs.cpp)
target_link_libraries(cirrt_benchmark PRIVATE cirrt::cirrt)
target_compile_options(cirrt_benchmark PRIVATE ${CIRRT_WARNINGS})
install(TARGETS cirrt_benchmark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(CIRRT_BUILD_TESTS)
    set(bench_dir ${CMAKE_CURRENT_BINARY_DIR}/benchmark_test)
    set(checks ${PROJECT_SOURCE_DIR}/tests/benchmark)
    # A tiny config end to end: log, database, every planner, our run columns, progress rows; and Planner Arena's
    # loader on the database when `make test` has installed it (build/plannerarena), else skipped (exit 77).
    add_test(NAME CirrtBenchmark.TinyConfigToDatabase
        COMMAND sh -c "rm -rf $1 && \"$0\" $2 --output $1 --jobs 2 --db $1/tiny.db >/dev/null && /usr/bin/python3 $3/check_benchmark_db.py $1/tiny.db"
                $<TARGET_FILE:cirrt_benchmark> ${bench_dir}/full ${data}/tiny_benchmark.cfg ${checks})
    set(plannerarena_python ${PROJECT_SOURCE_DIR}/build/plannerarena/bin/python)
    add_test(NAME PlannerArena.LoadsTheDatabase
        COMMAND sh -c "test -x $4 || { echo 'no Planner Arena in build/plannerarena: make test installs it'; exit 77; }; rm -rf $1 && \"$0\" $2 --output $1 --db $1/tiny.db --jobs 2 >/dev/null && /usr/bin/python3 $3/check_benchmark_db.py $1/tiny.db $4"
                $<TARGET_FILE:cirrt_benchmark> ${bench_dir}/arena ${data}/tiny_benchmark.cfg ${checks}
                ${plannerarena_python})
    set_tests_properties(PlannerArena.LoadsTheDatabase PROPERTIES SKIP_RETURN_CODE 77)
    # shards partition the runs: the union of 2 shards has the seeds of the unsharded run
    add_test(NAME CirrtBenchmark.ShardsPartitionTheRuns
        COMMAND sh -c "rm -rf $1 && \"$0\" $2 --output $1/full --jobs 2 >/dev/null 2>&1 && \"$0\" $2 --output $1 --shard 0/2 --jobs 2 >/dev/null 2>&1 && \"$0\" $2 --output $1 --shard 1/2 --jobs 2 >/dev/null 2>&1 && /usr/bin/python3 $3/check_shards.py $1/full/tiny.log $1/tiny.shard-0-of-2.log $1/tiny.shard-1-of-2.log"
                $<TARGET_FILE:cirrt_benchmark> ${bench_dir}/shards ${data}/tiny_benchmark.cfg ${checks})
    # a killed run is a crash in the log (and the database still builds); SIGINT stops everything, cleanly
    add_test(NAME CirrtBenchmark.KilledRunsAndInterruptions
        COMMAND /usr/bin/python3 ${checks}/check_interruptions.py $<TARGET_FILE:cirrt_benchmark>
                ${data}/ci_only_benchmark.cfg ${bench_dir}/interruptions)
    # a shard without runs of a config writes no log and is no error
    add_test(NAME CirrtBenchmark.EmptyShard
        COMMAND cirrt_benchmark ${data}/ci_only_benchmark.cfg --runs 1 --shard 5/10 --output ${bench_dir}/empty)
    set_tests_properties(CirrtBenchmark.EmptyShard PROPERTIES PASS_REGULAR_EXPRESSION "no runs in shard 5/10")
    # bad configs and options: exit status 2, the message naming the file, line and key
    foreach(case
            "section|${data}/bad_bench_section.cfg|line 9: unknown section"
            "planner|${data}/bad_bench_planner.cfg|line 10: planner 'rrtconnect': unknown planner"
            "ambiguous|${data}/bad_bench_ambiguous.cfg|line 10: planner 'rrt': ambiguous planner name 'rrt': one of geometric_rrt, control_rrt"
            "parameter|${data}/bad_bench_parameter.cfg|line 11: planner 'control_sst': parameter 'selection_radiuss'"
            "value|${data}/bad_bench_value.cfg|line 10: key 'time_limit' in .benchmark.: expected a number, got 'fast'"
            "world|${data}/bad_bench_world.cfg|line 2: key 'world'.*no_such_world.yaml"
            "shard|${data}/tiny_benchmark.cfg|--shard|2/2|--shard: expected 0 <= I < N"
            "runs|${data}/tiny_benchmark.cfg|--runs|0|--runs"
            "no_config|--jobs|2|no config file"
            "duplicate_names|${data}/bad_bench_duplicate.cfg|lines 10 and 11: two planners named 'CIRRTstar'"
            "two_configs_one_name|${data}/tiny_benchmark.cfg|${data}/ci_only_benchmark.cfg|both are problem 'tiny'"
            "unwritable_output|${data}/ci_only_benchmark.cfg|--output|/proc/cirrt|cannot create or write")
        string(REPLACE "|" ";" fields "${case}")
        list(GET fields 0 name)
        list(GET fields -1 message)
        list(REMOVE_AT fields 0 -1)
        add_test(NAME CirrtBenchmark.BadInputExits2_${name}
            COMMAND sh -c "\"$0\" --output ${bench_dir}/bad \"$@\" 2>&1; test $? -eq 2 && echo EXIT2"
                    $<TARGET_FILE:cirrt_benchmark> ${fields})
        set_tests_properties(CirrtBenchmark.BadInputExits2_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}(.|\n)*EXIT2")
    endforeach()
endif()
