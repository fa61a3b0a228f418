# Render tests: need a GL context. They force Mesa's llvmpipe so results do not depend on a GPU.
file(GLOB render_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(eclat_render_tests ${render_test_sources})
# eclat_cli_support: live_scene_test drives `eclat view`'s reload logic (LiveScene).
target_link_libraries(eclat_render_tests PRIVATE eclat_render eclat_cli_support GTest::gtest_main)
target_compile_definitions(eclat_render_tests PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eclat_warnings(eclat_render_tests)
gtest_discover_tests(eclat_render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}")
