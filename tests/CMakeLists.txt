include(GoogleTest)

add_executable(unit_tests
  unit/diagnostic_test.cpp
  unit/file_system_test.cpp
  unit/stage_engine_test.cpp
  unit/build_lock_test.cpp
  unit/parse_test.cpp
  unit/kinematics_test.cpp
  unit/image_compare_test.cpp
  unit/scene_model_test.cpp
  unit/layering_test.cpp
  unit/hash_cache_test.cpp)
target_link_libraries(unit_tests PRIVATE sp_stages sp_cli GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The shared libraries below the stages: the motion model and the stage file formats.
add_executable(motion_tests
  motion/collision_test.cpp
  motion/swing_pattern_test.cpp)
target_link_libraries(motion_tests PRIVATE sp_motion sp_stage_parse GTest::gtest_main)
target_compile_definitions(motion_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(motion_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

add_executable(formats_tests
  formats/formats_test.cpp)
target_link_libraries(formats_tests PRIVATE sp_formats GTest::gtest_main)
target_compile_definitions(formats_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(formats_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

add_subdirectory(bad-input)
add_subdirectory(golden)
add_subdirectory(crash)
add_subdirectory(determinism)
