# eclat-editor: GLFW + Dear ImGui 1.86 (Debian's libimgui-dev: libimgui.a, imgui.pc) around the
# engine's Renderer. The GLFW and OpenGL 3 backends ship only as example sources in the package's
# documentation folder; they are compiled from there (never copied into this repository), as an
# object library without our warning flags: warnings are errors in our code only.
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
if(NOT IMGUI_FOUND)
  message(FATAL_ERROR "eclat-editor needs Dear ImGui (imgui.pc): apt-get install libimgui-dev (scripts/install-deps.sh)")
endif()
set(ECLAT_IMGUI_BACKENDS_DIR "/usr/share/doc/libimgui-dev/examples/backends"
    CACHE PATH "Folder holding Dear ImGui's imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
set(eclat_imgui_backend_sources "")
foreach(file imgui_impl_glfw.cpp imgui_impl_opengl3.cpp)
  if(NOT EXISTS "${ECLAT_IMGUI_BACKENDS_DIR}/${file}")
    message(FATAL_ERROR "eclat-editor: Dear ImGui's backend source ${ECLAT_IMGUI_BACKENDS_DIR}/${file} is missing "
                        "(Debian's libimgui-dev installs it; or point -DECLAT_IMGUI_BACKENDS_DIR at a folder that has it)")
  endif()
  list(APPEND eclat_imgui_backend_sources "${ECLAT_IMGUI_BACKENDS_DIR}/${file}")
endforeach()
find_path(ECLAT_IMGUI_BACKEND_HEADERS imgui_impl_glfw.h PATHS ${IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends REQUIRED)

add_library(eclat_imgui_backends OBJECT ${eclat_imgui_backend_sources})
# GL functions come from libepoxy, as everywhere else in Éclat, not from the backend's own loader.
target_compile_definitions(eclat_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(eclat_imgui_backends PRIVATE "SHELL:-include epoxy/gl.h" -w)
target_include_directories(eclat_imgui_backends SYSTEM PUBLIC "${ECLAT_IMGUI_BACKEND_HEADERS}")
target_link_libraries(eclat_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::EPOXY glfw)

# Scripted input (mouse, drag, key ops) is sent as real X events through the XTEST extension
# (x11_input.hpp): libX11 and libXtst (Debian: libx11-dev, libxtst-dev).
find_package(X11 REQUIRED)
if(NOT X11_XTest_FOUND)
  message(FATAL_ERROR "eclat-editor needs libXtst (XTEST) for scripted input: apt-get install libxtst-dev (scripts/install-deps.sh)")
endif()

file(GLOB eclat_editor_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(eclat-editor ${eclat_editor_sources})
target_link_libraries(eclat-editor PRIVATE eclat_imgui_backends eclat_editor_core eclat_cli_support eclat_render X11::X11 X11::Xtst)
eclat_warnings(eclat-editor)
