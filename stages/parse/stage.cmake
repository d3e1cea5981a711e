# The parse stage: the scene file and its puppets -> scene.json, sourcemap.json (YAML through
# yaml-cpp, meshes through assimp, textures through OpenCV).
add_library(sp_stage_parse STATIC
  ${CMAKE_SOURCE_DIR}/stages/parse/asset_check.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/asset_decoder.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/image_outline.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/outline_check.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/parse_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/parse_run.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/puppet_parser.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/scene_parser.cpp
  ${CMAKE_SOURCE_DIR}/stages/parse/yaml_reader.cpp)
target_link_libraries(sp_stage_parse PUBLIC sp_pipeline sp_formats yaml-cpp assimp::assimp opencv_core opencv_imgproc Boost::headers)
target_include_directories(sp_stage_parse PUBLIC ${OpenCV_INCLUDE_DIRS})
