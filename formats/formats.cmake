# sp_formats: one reader/writer per file that passes between stages (issue 12): scene.json and
# sourcemap.json, the primary phase files and plan.json, trajectory.json, motion.json,
# frames.json and the frame PNGs (ISA-L's igzip and libdeflate), mix.json; and the audio clips and mix.wav (libsndfile). Links only the shared libraries below the stages.
add_library(sp_formats STATIC
  ${CMAKE_SOURCE_DIR}/formats/audio_file.cpp
  ${CMAKE_SOURCE_DIR}/formats/frame_png.cpp
  ${CMAKE_SOURCE_DIR}/formats/frames_file.cpp
  ${CMAKE_SOURCE_DIR}/formats/mix_file.cpp
  ${CMAKE_SOURCE_DIR}/formats/motion_file.cpp
  ${CMAKE_SOURCE_DIR}/formats/phase_file.cpp
  ${CMAKE_SOURCE_DIR}/formats/scene_file.cpp
  ${CMAKE_SOURCE_DIR}/formats/trajectory_file.cpp)
pkg_check_modules(SP_DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(SP_ISAL REQUIRED IMPORTED_TARGET libisal)
target_link_libraries(sp_formats PUBLIC sp_pipeline sp_motion PkgConfig::SNDFILE PkgConfig::SP_DEFLATE PkgConfig::SP_ISAL)
