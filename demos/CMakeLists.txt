add_executable(primitive_demo primitive_demo.cpp)
target_link_libraries(primitive_demo PRIVATE cirrt::cirrt)
target_compile_options(primitive_demo PRIVATE ${CIRRT_WARNINGS})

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
