add_test(NAME bad_input COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bad-input/run.sh $<TARGET_FILE:shadowplay>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
