add_test(NAME determinism_same_bytes COMMAND bash ${CMAKE_SOURCE_DIR}/tests/determinism/same_bytes.sh $<TARGET_FILE:shadowplay> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(determinism_same_bytes PROPERTIES TIMEOUT 1200)
