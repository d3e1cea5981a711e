add_test(NAME crash_kill_resume COMMAND bash ${CMAKE_SOURCE_DIR}/tests/crash/kill_resume.sh $<TARGET_FILE:shadowplay> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# A guard against a hang, not a speed target: under the sanitizers and on a loaded machine the
# scripted kills (now with the sound and caption stages) take well over 10 minutes.
set_tests_properties(crash_kill_resume PROPERTIES TIMEOUT 1800)
