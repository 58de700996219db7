find_package(Threads REQUIRED)
add_executable(primitive_demo primitive_demo.cpp)
target_link_libraries(primitive_demo PRIVATE cirrt::cirrt)
target_compile_options(primitive_demo PRIVATE ${CIRRT_WARNINGS})

add_executable(monte_carlo monte_carlo.cpp)
target_link_libraries(monte_carlo PRIVATE cirrt::cirrt Threads::Threads)
target_include_directories(monte_carlo PRIVATE ${PROJECT_SOURCE_DIR}/tools)  # tools/CommandLine.h
target_compile_options(monte_carlo PRIVATE ${CIRRT_WARNINGS})

add_executable(ci_vs_ce ci_vs_ce.cpp)
target_link_libraries(ci_vs_ce PRIVATE cirrt::cirrt)
target_compile_options(ci_vs_ce PRIVATE ${CIRRT_WARNINGS})

if(CIRRT_BUILD_TESTS)
    # Through tests/cli/run_and_check.py, as the tools' tests: the exit status, the message, every file written.
    set(out ${CMAKE_CURRENT_BINARY_DIR})
    set(configs ${PROJECT_SOURCE_DIR}/benchmark_configs)
    # the default primitive (1.5 s, sampled every 5 ms): its verdict, and 301 rows of 13 numbers after the header
    add_test(NAME PrimitiveDemo.WritesSamples
        COMMAND ${run_and_check} --remove ${out}/primitive_demo_test.csv
                --rows "${out}/primitive_demo_test.csv,# verdict feasible,=1"
                --rows "${out}/primitive_demo_test.csv,t(,[a-z_]+){12},=1"
                --rows "${out}/primitive_demo_test.csv,[-0-9.e+]+(,[-0-9.e+]+){12},301"
                -- $<TARGET_FILE:primitive_demo> --csv ${out}/primitive_demo_test.csv)
    # Bad input: exit status 2, a message naming the option and the value, no file written.
    cirrt_bad_input_tests(PREFIX PrimitiveDemo FILES ${out}/bad_@NAME@.csv
        COMMAND $<TARGET_FILE:primitive_demo> --csv ${out}/bad_@NAME@.csv
        CASES
            "duration|--duration|-1|duration must be positive and finite, got -1"
            "duration_nan|--duration|nan|--duration: 'nan' is not a number"
            "fmin|--fmin|31|maximum thrust must be at least the minimum thrust 31"
            "from|--from|1,2,3|--from: expected 9 comma-separated numbers, got '1,2,3'"
            "to|--to|1,2,3,4,5,6,7,8,x|--to: 'x' in '1,2,3,4,5,6,7,8,x' is not a finite number"
            "bogus|--bogus|1|--bogus: unknown option"
            "step|--step|0|--step: must be positive"
            "missing_value|--duration|--duration: missing value")
endif()

if(CIRRT_BUILD_TESTS)
    # The Monte Carlo program end to end on a few short runs, and its shards: the union of shards 0/2 and 1/2
    # runs exactly the seeds of the unsharded run (tests/cli/check_monte_carlo.py), and the plot script draws both.
    set(mc_dir ${CMAKE_CURRENT_BINARY_DIR}/mc_test)
    set(mc $<TARGET_FILE:monte_carlo> ${configs}/tunnel.cfg --runs 4 --time 0.05)
    set(runs_header "planner,run,seed,time,best_trajectory_time,nodes")
    set(summary_header "planner,time,runs,solved_fraction,median_best_trajectory_time,median_nodes")
    add_test(NAME MonteCarlo.ShardsPartitionTheRuns
        COMMAND ${run_and_check} --remove ${mc_dir}
                --csv "${mc_dir}/all.csv,${runs_header},8" --csv "${mc_dir}/a.csv,${runs_header},4"
                --csv "${mc_dir}/b.csv,${runs_header},4" --csv "${mc_dir}/s.csv,${summary_header},2"
                --csv "${mc_dir}/sa.csv,${summary_header},2" --csv "${mc_dir}/sb.csv,${summary_header},2"
                --png ${mc_dir}/mc.png --png ${mc_dir}/mc2.png --csv "${mc_dir}/s2.csv,${summary_header},2"
                -- /bin/mkdir -p ${mc_dir}
                --and ${mc} --jobs 2 --csv ${mc_dir}/all.csv --summary ${mc_dir}/s.csv
                --and ${mc} --shard 0/2 --csv ${mc_dir}/a.csv --summary ${mc_dir}/sa.csv
                --and ${mc} --shard 1/2 --csv ${mc_dir}/b.csv --summary ${mc_dir}/sb.csv
                --and /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/check_monte_carlo.py ${mc_dir}/all.csv
                      ${mc_dir}/a.csv ${mc_dir}/b.csv
                --and /usr/bin/python3 ${PROJECT_SOURCE_DIR}/demos/plot_monte_carlo.py ${mc_dir}/s.csv ${mc_dir}/mc.png
                --and /usr/bin/python3 ${PROJECT_SOURCE_DIR}/demos/plot_monte_carlo.py --runs ${mc_dir}/a.csv
                      ${mc_dir}/b.csv ${mc_dir}/mc2.png --summary ${mc_dir}/s2.csv)
    # the plot script refuses a shard given twice
    add_test(NAME MonteCarlo.PlotRefusesAShardTwice
        COMMAND ${run_and_check} --exit 1,2 --remove ${mc_dir}-twice.png --absent ${mc_dir}-twice.png
                -- /usr/bin/python3 ${PROJECT_SOURCE_DIR}/demos/plot_monte_carlo.py --runs ${mc_dir}/a.csv
                   ${mc_dir}/a.csv ${mc_dir}-twice.png)
    set_tests_properties(MonteCarlo.PlotRefusesAShardTwice PROPERTIES DEPENDS MonteCarlo.ShardsPartitionTheRuns)
    cirrt_bad_input_tests(PREFIX MonteCarlo FILES ${out}/bad_mc_@NAME@.csv
        COMMAND $<TARGET_FILE:monte_carlo> ${configs}/tunnel.cfg --csv ${out}/bad_mc_@NAME@.csv
        CASES
            "runs|--runs|x|--runs: expected an integer >= 1, got 'x'"
            "no_runs|--runs|0|--runs: expected an integer >= 1, got '0'"
            "jobs|--jobs|257|--jobs: expected an integer in \\[1, 256\\], got '257'"
            "time|--time|0|--time: expected a number of seconds >= 0.01, got '0'"
            "shard|--shard|2/2|--shard: expected 0 <= I < N, got '2/2'"
            "bogus|--bogus|--bogus: unknown option"
            "second_file|/nonexistent.cfg|/nonexistent.cfg: only one problem file is accepted")
endif()

# the OctoMap of benchmark_configs/room.bt, made by ray-casting a simulated depth sensor (make room-map)
add_executable(make_room_map make_room_map.cpp)
target_include_directories(make_room_map SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(make_room_map PRIVATE ${OCTOMAP_LIBRARIES} Eigen3::Eigen)
target_compile_options(make_room_map PRIVATE ${CIRRT_WARNINGS})

# the noisy sensor map of benchmark_configs/hall.cfg (make_room_map --scene hall): made by the build into the
# source tree's benchmark_configs/ (about 1 MB, 8 s; not committed), again only when the program's source changes
set(hall_map ${PROJECT_SOURCE_DIR}/benchmark_configs/hall.bt)
add_custom_command(OUTPUT ${hall_map}
    COMMAND make_room_map ${hall_map} --scene hall
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_room_map.cpp
    COMMENT "Scanning the hall of benchmark_configs/hall.cfg (demos/make_room_map --scene hall)")
add_custom_target(hall_map ALL DEPENDS ${hall_map})
# the same hall scanned without noise or dropouts, in the build tree: the noise-free twin of cirrt_perf's
# BM_NoisyHallFirstContact (BM_CleanHallFirstContact)
set(clean_hall_map ${PROJECT_BINARY_DIR}/hall_clean.bt)
add_custom_command(OUTPUT ${clean_hall_map}
    COMMAND make_room_map ${clean_hall_map} --scene hall --noise 0
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_room_map.cpp
    COMMENT "Scanning the hall without noise (demos/make_room_map --scene hall --noise 0)")
add_custom_target(clean_hall_map ALL DEPENDS ${clean_hall_map})
if(TARGET cirrt_perf)
    target_compile_definitions(cirrt_perf PRIVATE CIRRT_CLEAN_HALL_MAP="${clean_hall_map}")
endif()

if(CIRRT_BUILD_TESTS)
    # tests/test_octomap.cpp runs the generator: the room in every tree type and file it writes reads the same
    target_compile_definitions(cirrt_tests PRIVATE CIRRT_MAKE_ROOM_MAP="$<TARGET_FILE:make_room_map>")
    add_dependencies(cirrt_tests make_room_map)
    # the committed map is the one the program makes (byte for byte), and the room's CI plan bounces off its voxels
    add_test(NAME MakeRoomMap.RebuildsTheCommittedMap
        COMMAND ${run_and_check} --remove ${CMAKE_CURRENT_BINARY_DIR}/room_test.bt
                --output "resolution 0.05 m, [0-9]+ nodes"
                --same ${CMAKE_CURRENT_BINARY_DIR}/room_test.bt,${PROJECT_SOURCE_DIR}/benchmark_configs/room.bt
                -- $<TARGET_FILE:make_room_map> ${CMAKE_CURRENT_BINARY_DIR}/room_test.bt)
    add_test(NAME CirrtPlan.BouncesOffAVoxelWallOfTheRoom
        COMMAND ${run_and_check} --output "room: solved planner=CIRRTstar .* contacts=[1-9]"
                --json ${CMAKE_CURRENT_BINARY_DIR}/room_plan.json --remove ${CMAKE_CURRENT_BINARY_DIR}/room_plan.json
                --rows "${CMAKE_CURRENT_BINARY_DIR}/room_plan.json, *\"obstacle\": \"room_[0-9]+\",?,1"
                -- $<TARGET_FILE:cirrt_plan> ${PROJECT_SOURCE_DIR}/benchmark_configs/room.cfg --seed 12 --iterations 3000
                --time 60 --json ${CMAKE_CURRENT_BINARY_DIR}/room_plan.json)
    cirrt_bad_input_tests(PREFIX MakeRoomMap FILES ${CMAKE_CURRENT_BINARY_DIR}/room_bad.bt
        COMMAND $<TARGET_FILE:make_room_map> ${CMAKE_CURRENT_BINARY_DIR}/room_bad.bt
        CASES
            "resolution|--resolution|0|--resolution: expected a number in \\[0.01, 1\\], got '0'"
            "scene|--scene|cave|--scene: expected room or hall, got 'cave'"
            "noise|--noise|-1|--noise: expected a number in \\[0, 1\\], got '-1'"
            "option|--bogus|1|--bogus: unknown option"
            "missing_value|--scene|--scene: missing value"
            "tree|--tree|QuadTree|--tree: expected OcTree or ColorOcTree, got 'QuadTree'")
    add_test(NAME MakeRoomMap.RefusesAnOutputThatIsNoOctomapFile
        COMMAND ${run_and_check} --exit 2 --output "room.txt: expected a file name ending in .bt or .ot"
                --remove ${CMAKE_CURRENT_BINARY_DIR}/room.txt --absent ${CMAKE_CURRENT_BINARY_DIR}/room.txt
                -- $<TARGET_FILE:make_room_map> ${CMAKE_CURRENT_BINARY_DIR}/room.txt)
    # the build's hall map is the one the program makes (byte for byte), of about 10^6 occupied leaves; both
    # planners solve hall.cfg on it (3D, through the pillars; cirrt_plan checks the plan valid against the map).
    # No --json: its world of 3.7 x 10^5 boxes would make a plan file of 200 MB
    add_test(NAME MakeRoomMap.RebuildsTheHallMap
        COMMAND ${run_and_check} --remove ${CMAKE_CURRENT_BINARY_DIR}/hall_test.bt
                --output "resolution 0.05 m, [0-9]+ nodes, [0-9]+ leaves, (9[0-9]{5}|1[0-9]{6}) occupied"
                --same ${CMAKE_CURRENT_BINARY_DIR}/hall_test.bt,${hall_map}
                -- $<TARGET_FILE:make_room_map> ${CMAKE_CURRENT_BINARY_DIR}/hall_test.bt --scene hall)
    foreach(planner cirrtstar cerrtstar)
        add_test(NAME CirrtPlan.SolvesTheNoisyHall_${planner}
            COMMAND ${run_and_check} --output "hall: solved planner=(CI|CE)RRTstar"
                    -- $<TARGET_FILE:cirrt_plan> ${PROJECT_SOURCE_DIR}/benchmark_configs/hall.cfg --planner ${planner}
                    --seed 1 --iterations 2000 --time 120)
    endforeach()
endif()
