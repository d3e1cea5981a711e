# The report stage (issue 7): out/<scene>/report.html with a contact sheet (OpenCV) and SVG charts.
add_library(sp_stage_report STATIC
  ${CMAKE_SOURCE_DIR}/stages/report/contact_sheet.cpp
  ${CMAKE_SOURCE_DIR}/stages/report/report_html.cpp
  ${CMAKE_SOURCE_DIR}/stages/report/report_inputs.cpp
  ${CMAKE_SOURCE_DIR}/stages/report/report_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/report/report_run.cpp
  ${CMAKE_SOURCE_DIR}/stages/report/svg_charts.cpp)
target_link_libraries(sp_stage_report PUBLIC sp_pipeline sp_formats opencv_core opencv_imgproc)
target_include_directories(sp_stage_report PUBLIC ${OpenCV_INCLUDE_DIRS})

include(GoogleTest)
sp_add_gtest(report_tests LIBS sp_stages
  SOURCES ${CMAKE_SOURCE_DIR}/tests/report/report_test_support.cpp
  ${CMAKE_SOURCE_DIR}/tests/report/report_stage_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/report/svg_charts_test.cpp)

# Opens a built report in headless Chromium: no script error, a screenshot that is not blank.
add_executable(screenshot_check ${CMAKE_SOURCE_DIR}/tests/report/screenshot_check.cpp)
target_link_libraries(screenshot_check PRIVATE opencv_core opencv_imgcodecs)
target_include_directories(screenshot_check PRIVATE ${OpenCV_INCLUDE_DIRS})
find_program(SP_CHROMIUM chromium)
if(SP_CHROMIUM)
  add_test(NAME report_chromium
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report/chromium_check.sh $<TARGET_FILE:shadowplay> ${SP_CHROMIUM}
                   ${CMAKE_BINARY_DIR}/report-chromium
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(report_chromium PROPERTIES TIMEOUT 150)
else()
  message(STATUS "chromium not found: the report_chromium test is left out (apt-get install chromium)")
endif()
