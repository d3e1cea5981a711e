# The render stage (issue 6): OpenGL through OSMesa or EGL, shaders from shaders/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SP_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(SP_EGL REQUIRED IMPORTED_TARGET egl)

add_library(sp_stage_render STATIC
  ${CMAKE_SOURCE_DIR}/stages/render/egl_context.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/frame_pool.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/gl_api.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/gl_context.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/gl_program.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/osmesa_context.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/pose_source.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/render_assets.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/render_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/render_run.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/shader_sources.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/shadow_optics.cpp
  ${CMAKE_SOURCE_DIR}/stages/render/shadow_renderer.cpp)
# GL entry points are loaded through OSMesaGetProcAddress / eglGetProcAddress, so libGL is
# not linked; the headers come from libgl-dev (GL/glcorearb.h).
# libOSMesa is loaded when an OSMesa context is first made (osmesa_context.cpp), not linked: it
# links LLVM, which every process would otherwise load at its start.
target_link_libraries(sp_stage_render PUBLIC sp_pipeline sp_motion sp_formats PkgConfig::SP_EGL
                      assimp::assimp opencv_core opencv_imgproc ${CMAKE_DL_LIBS})
target_include_directories(sp_stage_render PUBLIC ${SP_OSMESA_INCLUDE_DIRS})
target_include_directories(sp_stage_render PUBLIC ${OpenCV_INCLUDE_DIRS})
set_source_files_properties(${CMAKE_SOURCE_DIR}/stages/render/shader_sources.cpp PROPERTIES
  COMPILE_DEFINITIONS "SP_RENDER_SHADER_DIR=\"${CMAKE_SOURCE_DIR}/shaders\"")

include(GoogleTest)
sp_add_gtest(render_tests LIBS sp_stages
  SOURCES ${CMAKE_SOURCE_DIR}/tests/render/render_test_support.cpp
  ${CMAKE_SOURCE_DIR}/tests/render/optics_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/render/shadow_render_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/render/render_stage_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/render/extra_parts_render_test.cpp
  PROPERTIES TIMEOUT 120)

if(SHADOWPLAY_TOOLS)
  add_executable(render_bench ${CMAKE_SOURCE_DIR}/tests/bench/render_bench.cpp)
  target_link_libraries(render_bench PRIVATE sp_stages opencv_imgcodecs)  # it times OpenCV's PNG writer too
  target_compile_definitions(render_bench PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# Writes the sample frames in docs/images/ (run by hand, see docs/rendering.md).
if(SHADOWPLAY_TOOLS)
  add_executable(make_docs_images ${CMAKE_SOURCE_DIR}/tests/render/make_docs_images.cpp)
  target_link_libraries(make_docs_images PRIVATE sp_stages opencv_imgcodecs)
endif()
