include(GoogleTest)

sp_add_gtest(unit_tests LIBS sp_stages sp_cli
  SOURCES unit/diagnostic_test.cpp
  unit/yaml_reader_test.cpp
  unit/parallel_test.cpp
  unit/file_system_test.cpp
  unit/stage_engine_test.cpp
  unit/build_lock_test.cpp
  unit/parse_test.cpp
  unit/image_outline_test.cpp
  unit/kinematics_test.cpp
  unit/image_compare_test.cpp
  unit/scene_model_test.cpp
  unit/layering_test.cpp
  unit/hash_cache_test.cpp
  unit/exception_guard_test.cpp
  unit/image_header_test.cpp
  unit/opencv_io_test.cpp
  fuzz/caching_asset_decoder_test.cpp
  fuzz/kept_yaml_loader_test.cpp
  fuzz/kept_puppet_loader_test.cpp
  fuzz/puppet_stage_test.cpp)

# The shared libraries below the stages: the motion model and the stage file formats.
sp_add_gtest(motion_tests LIBS sp_motion sp_stage_parse
  SOURCES motion/collision_test.cpp
  motion/triangulate_test.cpp
  motion/facing_test.cpp
  motion/swing_pattern_test.cpp)

sp_add_gtest(formats_tests LIBS sp_formats ${OpenCV_LIBS}
  SOURCES formats/formats_test.cpp)

add_subdirectory(bad-input)
add_subdirectory(golden)
add_subdirectory(crash)
add_subdirectory(determinism)

# The shadowplay command starts without OpenCV's file codecs and OSMesa, linked directly or
# through another library (pipeline/opencv_io.h and stages/render/osmesa_context.cpp load them
# when first used): they would bring some 240 shared libraries into every process start.
add_test(NAME startup_links_no_codecs
         COMMAND bash -c "! ldd \"$1\" | grep -E 'lib(opencv_imgcodecs|opencv_videoio|OSMesa)'" _ $<TARGET_FILE:shadowplay>)
