# sp_serve: `shadowplay serve` (issue 17): the HTTP server (cpp-httplib) on 127.0.0.1, the
# inotify watcher, the child builds and the page. Links only sp_pipeline; it reaches the stages
# through their files and through `shadowplay build` run as a child process.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(sp_serve STATIC
  ${CMAKE_SOURCE_DIR}/serve/build_runner.cpp
  ${CMAKE_SOURCE_DIR}/serve/file_watcher.cpp
  ${CMAKE_SOURCE_DIR}/serve/served_path.cpp
  ${CMAKE_SOURCE_DIR}/serve/serve_page.cpp
  ${CMAKE_SOURCE_DIR}/serve/serve_server.cpp)
target_link_libraries(sp_serve PUBLIC sp_pipeline PkgConfig::SP_HTTPLIB)

sp_add_gtest(serve_tests LIBS sp_serve
  SOURCES ${CMAKE_SOURCE_DIR}/tests/serve/served_path_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/serve/file_watcher_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/serve/build_runner_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/serve/serve_server_test.cpp)

# The whole loop in a browser: serve a copy of a small scene, load the page in headless
# Chromium, edit the scene, break it, and check what the page and /status.json show.
add_test(NAME serve_browser COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/serve/serve_browser_test.py
         $<TARGET_FILE:shadowplay> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(serve_browser PROPERTIES TIMEOUT 900)
