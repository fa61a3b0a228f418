# What every Éclat executable that renders shares: the verb-wide options (cli_common), the global
# --allow-path/--limits, and the live-reload, orbit, animation and screenshot pieces of a window.
# `eclat`, `eclat-editor` and the reload benchmark link it; their headers are included by name.
add_library(eclat_cli_support STATIC
  cli_common.cpp
  global_options.cpp
  live_scene.cpp
  orbit_camera.cpp
  screenshot_signal.cpp
  view_animation.cpp
  view_reload.cpp)
target_include_directories(eclat_cli_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(eclat_cli_support PUBLIC eclat_render CLI11::CLI11)
eclat_warnings(eclat_cli_support)
