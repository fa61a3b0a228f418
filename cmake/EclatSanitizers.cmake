# ECLAT_SANITIZE=address,undefined (scripts/test-sanitizers.sh) instruments everything this
# project compiles, our code and the tinygltf implementation we compile ourselves; prebuilt
# libraries (Mesa/llvmpipe, OpenImageIO, GoogleTest) stay uninstrumented. Every finding aborts
# the process (-fno-sanitize-recover=all), so a report can never pass as a warning.
set(ECLAT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(ECLAT_SANITIZE)
  set(eclat_sanitize_flags -fsanitize=${ECLAT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${eclat_sanitize_flags})
  add_link_options(${eclat_sanitize_flags})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's -fsanitize=address turns -Wmaybe-uninitialized into false positives, in libstdc++
    # itself (std::regex's std::function members, GCC 12 at -O1): the instrumentation confuses
    # its flow analysis. Our code gets the warning in the main build.
    list(APPEND eclat_warning_flags -Wno-maybe-uninitialized)
  endif()
  message(STATUS "Éclat: built with -fsanitize=${ECLAT_SANITIZE}")
endif()
