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
  unit/stage_runs_test.cpp
  unit/written_frames_test.cpp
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

# The shadowplay command starts without the libraries its stages' run() and the compare and
# experiment commands call (stages/stage_runs.h, cli/loaded_commands.h: modules loaded when
# there is work), nor OpenCV's file codecs and OSMesa (pipeline/opencv_io.h,
# stages/render/osmesa_context.cpp): they would bring some 90 shared libraries into every
# process start, a no-op build included. The test names each library that must not be there.
add_test(NAME startup_links_no_stage_libraries
         COMMAND bash -c "! ldd \"$1\" | grep -E 'lib(opencv_[a-z]+|OSMesa|ompl|fcl|ccd|octomap|assimp|gst[a-z]*-1\\.0|pango[a-z]*-1\\.0|cairo|yaml-cpp|sndfile|samplerate|EGL|gmp|mpfr|boost_[a-z_]+|tbb)\\.so'" _ $<TARGET_FILE:shadowplay>)
# A property of the release build: at the sanitizer build's -O1 the inline OpenCV code that
# pipeline/opencv_io.h's signatures bring is not optimised away, so libsp_pipeline.so needs
# OpenCV's core there (`make test-sanitize` leaves release_only tests out).
set_tests_properties(startup_links_no_stage_libraries PROPERTIES LABELS release_only)
