# Command-line tools, installed with the library.
add_executable(cirrt_plan cirrt_plan.cpp)
target_link_libraries(cirrt_plan PRIVATE cirrt::cirrt)
target_compile_options(cirrt_plan PRIVATE ${CIRRT_WARNINGS})
target_compile_definitions(cirrt_plan PRIVATE CIRRT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/demos/plot_plan.py")
install(TARGETS cirrt_plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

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
    # exit status 1: not solved in time
    add_test(NAME CirrtPlan.UnreachableGoalExits1
        COMMAND sh -c "\"$0\" \"$@\" >/dev/null 2>&1; test $? -eq 1" $<TARGET_FILE:cirrt_plan>
                ${data}/unreachable.cfg --time 0.2)
    # exit status 2 and a message naming the option, key or file
    foreach(case
            "missing_file|--planner|cirrtstar|/nonexistent.cfg|nonexistent.cfg"
            "unknown_planner|${configs}/tunnel.cfg|--planner|rrt|unknown planner 'rrt'"
            "bad_time|${configs}/tunnel.cfg|--time|-1|--time"
            "bad_seed|${configs}/tunnel.cfg|--seed|x|--seed"
            "unknown_option|${configs}/tunnel.cfg|--bogus|--bogus"
            "bad_planner_value|${data}/bad_planner.cfg|goal_bias"
            "unknown_planner_parameter|${data}/unknown_param.cfg|line 11.*range.*unknown parameter")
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

add_executable(cirrt_benchmark cirrt_benchmark.cpp)
target_link_libraries(cirrt_benchmark PRIVATE cirrt::cirrt)
target_compile_options(cirrt_benchmark PRIVATE ${CIRRT_WARNINGS})
install(TARGETS cirrt_benchmark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
