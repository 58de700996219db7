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
    add_test(NAME PrimitiveDemo.WritesSamples
        COMMAND primitive_demo --csv ${CMAKE_CURRENT_BINARY_DIR}/primitive_demo_test.csv)
    # Bad input: exit status 2 and a message naming the option.
    foreach(bad "--duration;-1" "--duration;nan" "--fmin;31" "--from;1,2,3" "--to;1,2,3,4,5,6,7,8,x" "--bogus;1"
                "--step;0" "--duration")
        string(REPLACE ";" "_" name "${bad}")
        add_test(NAME PrimitiveDemo.BadInputExits2${name}
            COMMAND sh -c "\"$0\" \"$@\" 2>/dev/null; test $? -eq 2" $<TARGET_FILE:primitive_demo> ${bad})
    endforeach()
endif()

if(CIRRT_BUILD_TESTS)
    # The Monte Carlo program end to end on a few short runs, and its shards: the union of shards 0/2 and 1/2
    # runs exactly the seeds of the unsharded run.
    set(mc_dir ${CMAKE_CURRENT_BINARY_DIR}/mc_test)
    add_test(NAME MonteCarlo.ShardsPartitionTheRuns
        COMMAND sh -c "mkdir -p $1 && \"$0\" $2 --runs 4 --time 0.05 --jobs 2 --csv $1/all.csv --summary $1/s.csv 2>/dev/null && \"$0\" $2 --runs 4 --time 0.05 --shard 0/2 --csv $1/a.csv --summary $1/sa.csv 2>/dev/null && \"$0\" $2 --runs 4 --time 0.05 --shard 1/2 --csv $1/b.csv --summary $1/sb.csv 2>/dev/null && cut -d, -f1,3 $1/all.csv | sort -u > $1/all.seeds && cat $1/a.csv $1/b.csv | grep -v ^planner | cut -d, -f1,3 | sort -u > $1/ab.seeds && grep -v ^planner $1/all.seeds | diff - $1/ab.seeds && test $(grep -c CIRRTstar $1/all.seeds) -eq 4 && /usr/bin/python3 $3 $1/s.csv $1/mc.png && test -s $1/mc.png && /usr/bin/python3 $3 --runs $1/a.csv $1/b.csv $1/mc2.png --summary $1/s2.csv && test -s $1/mc2.png && ! /usr/bin/python3 $3 --runs $1/a.csv $1/a.csv $1/mc3.png 2>/dev/null"
                $<TARGET_FILE:monte_carlo> ${mc_dir} ${PROJECT_SOURCE_DIR}/benchmark_configs/tunnel.cfg
                ${PROJECT_SOURCE_DIR}/demos/plot_monte_carlo.py)
    foreach(bad "--runs;x" "--time;0" "--shard;2/2" "--bogus" "/nonexistent.cfg")
        string(REPLACE ";" "_" name "${bad}")
        string(REPLACE "/" "_" name "${name}")
        add_test(NAME MonteCarlo.BadInputExits2${name}
            COMMAND sh -c "\"$0\" \"$@\" 2>/dev/null; test $? -eq 2" $<TARGET_FILE:monte_carlo>
                    ${PROJECT_SOURCE_DIR}/benchmark_configs/tunnel.cfg ${bad})
    endforeach()
endif()
