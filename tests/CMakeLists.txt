include(GoogleTest)

add_executable(unit_tests
  unit/diagnostic_test.cpp
  unit/file_system_test.cpp
  unit/stage_engine_test.cpp
  unit/build_lock_test.cpp
  unit/parse_test.cpp
  unit/kinematics_test.cpp
  unit/image_compare_test.cpp
  unit/scene_model_test.cpp)
target_link_libraries(unit_tests PRIVATE sp_stages sp_cli GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

add_subdirectory(bad-input)
add_subdirectory(golden)
add_subdirectory(crash)
add_subdirectory(determinism)
