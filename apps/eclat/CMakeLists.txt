file(GLOB eclat_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(eclat ${eclat_cli_sources})
target_link_libraries(eclat PRIVATE eclat_render CLI11::CLI11)
eclat_warnings(eclat)
