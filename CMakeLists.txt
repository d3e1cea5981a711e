cmake_minimum_required(VERSION 3.25)
project(shadowplay VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The stage code is also linked into the modules the shadowplay command loads (stages/stage_runs.h,
# cli/loaded_commands.h), so every library is position-independent; calls inside a library stay
# direct (no interposition), as in an executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SHADOWPLAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SHADOWPLAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The benchmarks (tests/bench/) and the asset generators (tools/): no test runs them, so the
# sanitizer build (`make test-sanitize`) leaves them out to save CI time; the release build
# keeps them compiling.
option(SHADOWPLAY_TOOLS "Build the benchmarks and the asset generators" ON)

option(SHADOWPLAY_FUZZ "Build the libFuzzer target parse_fuzzer (needs clang)" OFF)
if(SHADOWPLAY_FUZZ)
  # Coverage guides the fuzzer through our code only (tests/fuzz/coverage-ignorelist.txt says
  # why); a change to that list needs a clean rebuild of build-fuzz.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fsanitize-coverage-ignorelist=${CMAKE_SOURCE_DIR}/tests/fuzz/coverage-ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(Boost REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)

add_compile_options(-Wall -Wextra)

# The stage engine and the shared model: a shared library, so that the shadowplay command and
# the modules it loads share one copy of its state (the interrupt flag).
add_library(sp_pipeline SHARED
  pipeline/build_lock.cpp
  pipeline/diagnostic.cpp
  pipeline/file_system.cpp
  pipeline/hash.cpp
  pipeline/hash_cache.cpp
  pipeline/image_header.cpp
  pipeline/interrupt.cpp
  pipeline/kinematics.cpp
  pipeline/module_loader.cpp
  pipeline/opencv_io.cpp
  pipeline/parallel.cpp
  pipeline/progress.cpp
  pipeline/quiet_stderr.cpp
  pipeline/scene_model.cpp
  pipeline/stage_engine.cpp
  pipeline/unit_cache.cpp
  pipeline/written_hashes.cpp
  pipeline/written_frames.cpp)
target_include_directories(sp_pipeline PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sp_pipeline PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads PNG::PNG JPEG::JPEG
                      opencv_core ${CMAKE_DL_LIBS})
target_include_directories(sp_pipeline PUBLIC ${OpenCV_INCLUDE_DIRS})
# OpenCV's image and video file codecs, as a module that pipeline/opencv_io.cpp loads on first
# use (beside the executable, else here): linked, they would load some 240 libraries (FFmpeg,
# GDAL, GDCM) at every process start. Nothing else links opencv_imgcodecs or opencv_videoio
# but tests and tools that call them directly.
add_library(sp_opencv_io MODULE pipeline/opencv_io_module.cpp)
target_include_directories(sp_opencv_io PRIVATE ${CMAKE_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(sp_opencv_io PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
set_target_properties(sp_opencv_io PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(sp_pipeline sp_opencv_io)
set_source_files_properties(pipeline/opencv_io.cpp PROPERTIES
  COMPILE_DEFINITIONS "SP_OPENCV_IO_MODULE=\"$<TARGET_FILE:sp_opencv_io>\"")

# Below the stages, shared by several of them (docs/architecture.md): the motion model and the
# files that pass between stages.
include(motion/motion.cmake)
include(formats/formats.cmake)

enable_testing()
include(GoogleTest)

# A GoogleTest executable that ctest runs from the source root:
#   sp_add_gtest(name LIBS lib... SOURCES file... [PROPERTIES prop value...])
function(sp_add_gtest name)
  cmake_parse_arguments(T "" "" "LIBS;SOURCES;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # Tests may call OpenCV's codecs directly (reading back frames and films they check).
  target_link_libraries(${name} PRIVATE ${T_LIBS} opencv_imgcodecs opencv_videoio GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(T_PROPERTIES)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES ${T_PROPERTIES})
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# The stages, one folder and one library (sp_stage_<name>) each; a stage library links only the
# shared libraries above. sp_stages is the registry, which links every stage that is built.
add_library(sp_stages STATIC stages/registry.cpp stages/stage_runs.cpp stages/stage_runs_loader.cpp)
include(stages/parse/stage.cmake)
target_link_libraries(sp_stages PUBLIC sp_stage_parse)
set(SHADOWPLAY_STAGES "primary;secondary;legs;render;mix;encode;report" CACHE STRING
    "Stage folders after parse whose stage.cmake is included (all by default)")
# Build folders configured before the mix stage existed hold the old list in their cache.
if("encode" IN_LIST SHADOWPLAY_STAGES AND NOT "mix" IN_LIST SHADOWPLAY_STAGES)
  list(FIND SHADOWPLAY_STAGES encode SP_ENCODE_AT)
  list(INSERT SHADOWPLAY_STAGES ${SP_ENCODE_AT} mix)
endif()
foreach(stage ${SHADOWPLAY_STAGES})
  include(${CMAKE_SOURCE_DIR}/stages/${stage}/stage.cmake)
  target_link_libraries(sp_stages PUBLIC sp_stage_${stage})
endforeach()

# Every stage's run() as a module (stages/stage_runs.h), which the shadowplay command loads
# (beside itself, else here) when a stage first runs.
add_library(sp_stage_runs MODULE stages/stage_runs_module.cpp)
target_link_libraries(sp_stage_runs PRIVATE sp_stages)
set_target_properties(sp_stage_runs PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set_source_files_properties(stages/stage_runs_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS "SP_STAGE_RUNS_MODULE=\"$<TARGET_FILE:sp_stage_runs>\"")

# Command-line helpers (image comparison for `compare` and the golden tests).
find_package(OpenCV REQUIRED COMPONENTS quality)
add_library(sp_cli STATIC cli/image_compare.cpp cli/exception_guard.cpp cli/loaded_commands.cpp)
target_link_libraries(sp_cli PUBLIC sp_pipeline opencv_core opencv_imgproc opencv_quality)
target_include_directories(sp_cli PUBLIC ${OpenCV_INCLUDE_DIRS})

include(serve/serve.cmake)

# The work of `compare` and `experiment` as a module (cli/loaded_commands.h).
add_library(sp_commands MODULE cli/commands_module.cpp)
target_link_libraries(sp_commands PRIVATE sp_cli sp_stages)
set_target_properties(sp_commands PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set_source_files_properties(cli/loaded_commands.cpp PROPERTIES
  COMPILE_DEFINITIONS "SP_COMMANDS_MODULE=\"$<TARGET_FILE:sp_commands>\"")

# The command links the stages' keys and the engine; --as-needed keeps out of its start every
# library that only the modules above call.
add_executable(shadowplay cli/main.cpp)
target_link_libraries(shadowplay PRIVATE sp_stages sp_cli sp_serve CLI11::CLI11)
target_link_options(shadowplay PRIVATE -Wl,--as-needed)
add_dependencies(shadowplay sp_stage_runs sp_commands)
target_compile_definitions(shadowplay PRIVATE SHADOWPLAY_VERSION="${PROJECT_VERSION}")

# Asset generator for the shipped puppet's meshes and textures (tools/).
if(SHADOWPLAY_TOOLS)
  add_executable(make_puppet_assets tools/make_puppet_assets.cpp)
  target_link_libraries(make_puppet_assets PRIVATE sp_stages opencv_imgcodecs)
endif()
# Draws the shipped puppets as carved RGBA part images and writes their puppet.yaml (tools/).
if(SHADOWPLAY_TOOLS)
  add_executable(make_puppet_images tools/make_puppet_images.cpp)
  target_link_libraries(make_puppet_images PRIVATE ${OpenCV_LIBS})
  target_include_directories(make_puppet_images PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()

# Benchmark: a no-op rebuild with and without the stat cache (a plain program printing figures).
if(TARGET sp_stage_report AND SHADOWPLAY_TOOLS)
  add_executable(noop_bench tests/bench/noop_bench.cpp)
  target_link_libraries(noop_bench PRIVATE sp_stages)
endif()

# Benchmark: preparing large traced obstacles, CGAL's triangulation beside the former ear clipping.
if(SHADOWPLAY_TOOLS)
  add_executable(obstacle_bench tests/bench/obstacle_bench.cpp)
  target_link_libraries(obstacle_bench PRIVATE sp_stages)
  target_compile_definitions(obstacle_bench PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# Synthesiser of the bridge scene's soundtrack clips (tools/, scenes/sound/).
if(SHADOWPLAY_TOOLS)
  add_executable(make_bridge_sound tools/make_bridge_sound.cpp)
  target_link_libraries(make_bridge_sound PRIVATE PkgConfig::SNDFILE)
endif()

add_subdirectory(tests)

if(SHADOWPLAY_FUZZ)
  add_executable(parse_fuzzer tests/fuzz/parse_fuzzer.cpp)
  target_link_libraries(parse_fuzzer PRIVATE sp_stage_parse)
  target_link_options(parse_fuzzer PRIVATE -fsanitize=fuzzer)
  # The readers of trajectory.json and motion.json (sp_formats; the fuzz build configures no
  # stage past parse).
  add_executable(stage_files_fuzzer tests/fuzz/stage_files_fuzzer.cpp)
  target_link_libraries(stage_files_fuzzer PRIVATE sp_formats)
  target_link_options(stage_files_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
