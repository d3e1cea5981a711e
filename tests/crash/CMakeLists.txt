add_test(NAME crash_kill_resume COMMAND bash ${CMAKE_SOURCE_DIR}/tests/crash/kill_resume.sh $<TARGET_FILE:shadowplay> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(crash_kill_resume PROPERTIES TIMEOUT 900)
