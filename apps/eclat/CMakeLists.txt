file(GLOB eclat_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/snapshot/*.cpp")
add_executable(eclat ${eclat_cli_sources})
# snapshot/ files include "snapshot/..." from here; the verb-wide "cli_common.hpp" comes with
# eclat_cli_support (apps/cli_support/, shared with eclat-editor).
target_include_directories(eclat PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(eclat PRIVATE eclat_cli_support eclat_render CLI11::CLI11)
eclat_warnings(eclat)
# An installed layout: bin/eclat, and lib/eclat/libeclat_oiio.so where eclat looks for it (assets/oiio_module.hpp).
install(TARGETS eclat RUNTIME DESTINATION bin)
