# One static library per layer; each links only the layers below it, and includes only their
# headers: the build refuses an include upward or sideways, or two files including each other
# (cmake/EclatLayers.cmake). A new layer is one eclat_layer() line, nothing else.
include(EclatLayers)
function(eclat_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  string(REPLACE "/" "_" target "${name}")
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(sources)
    add_library(eclat_${target} STATIC ${sources})
    target_include_directories(eclat_${target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(eclat_${target} PUBLIC ${L_DEPS})
    eclat_warnings(eclat_${target})
  else()  # header-only so far
    add_library(eclat_${target} INTERFACE)
    target_include_directories(eclat_${target} INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(eclat_${target} INTERFACE ${L_DEPS})
  endif()
  eclat_layer_register("${CMAKE_CURRENT_SOURCE_DIR}" "${name}" eclat_${target} ${L_DEPS})
endfunction()

eclat_layer(core DEPS glm::glm nlohmann_json::nlohmann_json Threads::Threads)
eclat_layer(assets DEPS eclat_core PkgConfig::SPNG PkgConfig::TURBOJPEG draco::draco ${CMAKE_DL_LIBS})
# libdeflate, when present, inflates the plainest PNGs (assets/png_inflate.hpp); without it
# libspng decodes them, to the same bytes.
if(LIBDEFLATE_FOUND)
  target_link_libraries(eclat_assets PUBLIC PkgConfig::LIBDEFLATE)
  target_compile_definitions(eclat_assets PRIVATE ECLAT_HAVE_LIBDEFLATE=1)
endif()
# OpenImageIO (~260 shared libraries, ~150 ms to load) is not linked into anything of ours: it
# is the module libeclat_oiio.so, dlopen()ed on first need (assets/oiio_module.hpp). The module
# links OpenImageIO and nothing of ours; the build's own copy is the last place looked for it,
# and it is built before the assets library, so every executable of the build finds it.
file(GLOB oiio_module_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/assets/oiio/*.cpp")
add_library(eclat_oiio MODULE ${oiio_module_sources})
target_include_directories(eclat_oiio PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
# OpenColorIO (which OpenImageIO links already) bakes Blender's Filmic view (oiio_filmic.cpp).
target_link_libraries(eclat_oiio PRIVATE PkgConfig::OIIO PkgConfig::OCIO)
set_target_properties(eclat_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME "eclat_oiio" CXX_VISIBILITY_PRESET hidden
                                            VISIBILITY_INLINES_HIDDEN ON)
eclat_warnings(eclat_oiio)
add_dependencies(eclat_assets eclat_oiio)
target_compile_definitions(eclat_assets PRIVATE ECLAT_OIIO_MODULE_BUILD_PATH="$<TARGET_FILE:eclat_oiio>")
install(TARGETS eclat_oiio LIBRARY DESTINATION lib/eclat)
# The pass graph (parse, compile, alias, view names) is pure C++ (no GL), so it is unit-tested
# on JSON alone; the scene names its default view with it, the renderer executes it.
eclat_layer(graph DEPS eclat_core)
eclat_layer(scene DEPS eclat_assets eclat_graph)
eclat_layer(platform DEPS eclat_core PkgConfig::EPOXY OpenGL::EGL glfw)
# The frame builder (camera, lights, shadow fit, draw lists, material blocks) is CPU only, so it
# is unit-tested without a GL context; the renderer uploads and draws what it builds.
eclat_layer(render/frame DEPS eclat_scene eclat_graph)
eclat_layer(render DEPS eclat_render_frame eclat_scene eclat_platform eclat_graph PkgConfig::EPOXY)
# One executor per pass kind (render/passes/pass_executors.hpp) belongs to the render layer.
file(GLOB render_pass_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/render/passes/*.cpp")
target_sources(eclat_render PRIVATE ${render_pass_sources})
target_compile_definitions(eclat_core PRIVATE ECLAT_DATA_DIR="${PROJECT_SOURCE_DIR}")
