# Warnings are errors in our code only; third-party headers come in as SYSTEM includes.
function(eclat_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wshadow=local -Wnon-virtual-dtor
    # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
    -Wno-restrict)
endfunction()
