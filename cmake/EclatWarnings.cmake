# Warnings are errors in our code only; third-party headers come in as SYSTEM includes.
# The same intent under both compilers the project builds with (g++-12, clang++-16), each in
# its own spelling: a flag one compiler does not know is itself an error under -Werror.
set(eclat_warning_flags -Wall -Wextra -Werror -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND eclat_warning_flags
    # A local shadowing a local or a parameter; GCC's plain -Wshadow also flags members and
    # globals, which the code does on purpose (constructor parameters named as their fields).
    -Wshadow=local
    # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
    -Wno-restrict)
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Clang's -Wshadow: a local shadowing a local, a parameter or a global (its field shadowing,
  # -Wshadow-field*, stays off as GCC's does). A lambda parameter shadowing an uncaptured local,
  # which GCC's -Wshadow=local also flags, is Clang's -Wshadow-uncaptured-local: left to GCC.
  list(APPEND eclat_warning_flags -Wshadow)
endif()

function(eclat_warnings target)
  target_compile_options(${target} PRIVATE ${eclat_warning_flags})
endfunction()
