# What the command-line tests share (tools/ and demos/).

# tests/cli/run_and_check.py: runs a command and checks its exit status, its output and every file it writes.
set(run_and_check /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/run_and_check.py)

# cirrt_bad_input_tests(PREFIX name [FILES file...] COMMAND word... CASES "case|argument...|message"...)
#
# One test PREFIX.BadInputExits2_<case> per case: COMMAND with the case's arguments in place of the word @ARGS@
# (appended when COMMAND has none) must exit with status 2, print a match of the case's message (a regular
# expression), and write none of FILES (removed before it runs). @NAME@ in FILES and COMMAND stands for the
# case's name.
function(cirrt_bad_input_tests)
    cmake_parse_arguments(PARSE_ARGV 0 BAD "" "PREFIX" "FILES;COMMAND;CASES")
    foreach(case IN LISTS BAD_CASES)
        string(REPLACE "|" ";" fields "${case}")
        list(GET fields 0 name)
        list(GET fields -1 message)
        list(REMOVE_AT fields 0 -1)
        set(checks)
        foreach(file IN LISTS BAD_FILES)
            string(REPLACE "@NAME@" "${name}" file "${file}")
            list(APPEND checks --remove ${file} --absent ${file})
        endforeach()
        set(command)
        set(placed FALSE)
        foreach(word IN LISTS BAD_COMMAND)
            if(word STREQUAL "@ARGS@")
                list(APPEND command ${fields})
                set(placed TRUE)
            else()
                string(REPLACE "@NAME@" "${name}" word "${word}")
                list(APPEND command "${word}")
            endif()
        endforeach()
        if(NOT placed)
            list(APPEND command ${fields})
        endif()
        add_test(NAME ${BAD_PREFIX}.BadInputExits2_${name}
            COMMAND ${run_and_check} --exit 2 --output "${message}" ${checks} -- ${command})
    endforeach()
endfunction()
