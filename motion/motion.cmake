# sp_motion: the motion model several stages share (issue 12): triangulation (CGAL) and the FCL
# collision world, the configuration validator, the swing pattern, seeded OMPL sampling, the
# configuration-space bounds, what a phase plan is, and timed paths. Links only sp_pipeline.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
# CGAL (header-only): the constrained Delaunay triangulation of outlines.
find_package(CGAL REQUIRED)

add_library(sp_motion STATIC
  ${CMAKE_SOURCE_DIR}/motion/collision_world.cpp
  ${CMAKE_SOURCE_DIR}/motion/configuration_bounds.cpp
  ${CMAKE_SOURCE_DIR}/motion/configuration_validator.cpp
  ${CMAKE_SOURCE_DIR}/motion/facing.cpp
  ${CMAKE_SOURCE_DIR}/motion/phase_plan.cpp
  ${CMAKE_SOURCE_DIR}/motion/seeded_sampler.cpp
  ${CMAKE_SOURCE_DIR}/motion/swing_pattern.cpp
  ${CMAKE_SOURCE_DIR}/motion/timed_path.cpp
  ${CMAKE_SOURCE_DIR}/motion/triangulate.cpp)
target_include_directories(sp_motion SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(sp_motion PUBLIC sp_pipeline ${OMPL_LIBRARIES} fcl)
target_link_libraries(sp_motion PRIVATE CGAL::CGAL)
