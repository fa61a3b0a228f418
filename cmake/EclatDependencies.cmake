# All dependencies are Debian 12 packages (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(draco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(Threads REQUIRED)

# OpenImageIO's CMake target drags in /usr/include/opencv4 (absent without libopencv-dev);
# its pkg-config module does not, so we use that.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)  # Filmic's tables, in the module only
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# PNG and JPEG, the formats every start-up decodes, go through libspng and TurboJPEG: small
# libraries with no dependency tree, where OpenImageIO loads ~260 shared libraries.
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
# Optional: libdeflate (libdeflate-dev) inflates goldens and plain PNG textures ~2-3x faster
# than zlib; the pixels are the same without it (bench/README.md, "Session 10, golden").
pkg_check_modules(LIBDEFLATE IMPORTED_TARGET libdeflate)

# tiny_gltf.h is header-only in use: we compile it ourselves (with Draco, without stb).
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

if(ECLAT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(ECLAT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
