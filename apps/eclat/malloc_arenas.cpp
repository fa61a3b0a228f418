#include "malloc_arenas.hpp"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace eclat::cli {

void use_one_malloc_arena() {
#if defined(__GLIBC__) && defined(M_ARENA_MAX)
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (std::getenv("MALLOC_ARENA_MAX") || (tunables && std::strstr(tunables, "glibc.malloc.arena_max"))) return;
    mallopt(M_ARENA_MAX, 1);  // a hint: failure leaves glibc's default, which works, only slower
#endif
}

}  // namespace eclat::cli
