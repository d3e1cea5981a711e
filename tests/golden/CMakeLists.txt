foreach(scene bridge boiler terrain)
  add_test(NAME build_scene_${scene}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/golden/build_scenes.sh $<TARGET_FILE:shadowplay> scenes/${scene}.yaml
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
