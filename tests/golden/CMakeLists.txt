foreach(scene bridge boiler terrain stairs there-and-back meeting)
  add_test(NAME build_scene_${scene}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/golden/build_scenes.sh $<TARGET_FILE:shadowplay> scenes/${scene}.yaml
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # Under the sanitizers (make test-sanitize: -LE release_only) only the meeting's whole film is
  # built, the scene that runs the most code (a cast, avoid, props, dangling parts, scenery); the
  # others' full films cost about 90 s each there, and their small variants run below.
  if(NOT scene STREQUAL "meeting")
    set_tests_properties(build_scene_${scene} PROPERTIES LABELS release_only)
  endif()
endforeach()

# Golden tests (issue 7): the small variants in scenes/ are built through render once per run
# (golden_build_<scene>, a fixture), then the plan, the motion and the key-frame renders are
# checked against expected/<scene>/. SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden rewrites them.
# A frame failure leaves <build>/golden/failures/<scene>/index.html (expected, actual, diff).
add_executable(golden_check golden_check.cpp golden_data.cpp golden_frames.cpp)
target_link_libraries(golden_check PRIVATE sp_stages sp_cli opencv_imgcodecs)
set(golden_work ${CMAKE_BINARY_DIR}/golden)
set(golden_expected ${CMAKE_SOURCE_DIR}/tests/golden/expected)
foreach(scene bridge boiler terrain stairs there-and-back meeting pocket)
  set(args tests/golden/scenes/${scene}.yaml ${golden_work} ${golden_expected})
  add_test(NAME golden_build_${scene} COMMAND golden_check build ${args} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(golden_build_${scene} PROPERTIES FIXTURES_SETUP golden_${scene} TIMEOUT 300)
  foreach(check plan motion frames)
    add_test(NAME golden_${check}_${scene} COMMAND golden_check ${check} ${args} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(golden_${check}_${scene} PROPERTIES FIXTURES_REQUIRED golden_${scene} SKIP_RETURN_CODE 77 TIMEOUT 60)
  endforeach()
endforeach()
