include(GoogleTest)

# Unit tests: no GL context needed.
file(GLOB unit_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(eclat_unit_tests ${unit_sources})
target_link_libraries(eclat_unit_tests PRIVATE eclat_scene eclat_render_graph GTest::gtest_main)
target_compile_definitions(eclat_unit_tests PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_unit_tests)
gtest_discover_tests(eclat_unit_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt")
  add_subdirectory(render)
endif()
