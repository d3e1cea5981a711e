# 24 kills spread over the whole build; under the sanitizers 8 (the spread of kill points is the
# release suite's to check, the memory of each resume the sanitizers'; 24 cost ~7 minutes there).
if(SHADOWPLAY_SANITIZE)
  set(crash_kills 8)
else()
  set(crash_kills 24)
endif()
add_test(NAME crash_kill_resume
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/crash/kill_resume.sh $<TARGET_FILE:shadowplay> tests/crash/small.yaml ${crash_kills}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# A guard against a hang, not a speed target: under the sanitizers and on a loaded machine the
# scripted kills (now with the sound and caption stages) take well over 10 minutes.
set_tests_properties(crash_kill_resume PROPERTIES TIMEOUT 1800)
