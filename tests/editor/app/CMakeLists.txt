# eclat-editor end to end under Xvfb (window.editor_*): each test runs the editor through
# xvfb-run and reads its screenshots; the panels' rectangles come from editor/app/layout.hpp.
add_executable(eclat_editor_app_tests editor_app_test.cpp editor_incremental_test.cpp editor_input_test.cpp editor_reload_test.cpp
               editor_override_test.cpp)
target_link_libraries(eclat_editor_app_tests PRIVATE eclat_assets GTest::gtest_main)
target_include_directories(eclat_editor_app_tests PRIVATE "${PROJECT_SOURCE_DIR}/editor/app" "${PROJECT_SOURCE_DIR}/tests/editor/world")
target_compile_definitions(eclat_editor_app_tests PRIVATE ECLAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ECLAT_EDITOR="$<TARGET_FILE:eclat-editor>" ECLAT_CLI="$<TARGET_FILE:eclat>"
                           ECLAT_TEST_OUT="${CMAKE_BINARY_DIR}/editor-app-test")
add_dependencies(eclat_editor_app_tests eclat-editor eclat)
eclat_warnings(eclat_editor_app_tests)
gtest_discover_tests(eclat_editor_app_tests TEST_PREFIX "window.editor_" DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "${ECLAT_TEST_ENV}" TIMEOUT 300)
