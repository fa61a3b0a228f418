#pragma once
// One malloc arena for the whole process instead of one per thread.
//
// Images are decoded on worker threads and uploaded and freed on the GL thread. With glibc's
// per-thread arenas a decoded buffer goes back, when freed, to the arena of the thread that
// decoded it, which trims its heap back to the kernel; the next image's buffer (and Mesa's copy
// of it, allocated on the GL thread in the main arena) then faults in fresh pages that the kernel
// zeroes first. One arena keeps freed buffers for the next allocation of any thread: on
// bench/snapshot_batch.sh's repeated batch, minor page faults fall from ~31,800 to ~16,000 a run
// and its CPU time by ~8 % (bench/README.md, "Session 12, arena"). The threads allocate little
// else, so the arena's lock is not contended.
namespace eclat::cli {

// Caps glibc's arenas at one (mallopt M_ARENA_MAX), unless the user's GLIBC_TUNABLES already
// says how many (glibc.malloc.arena_max) or MALLOC_ARENA_MAX is set. Call before any thread
// starts: arenas made before it stay. Does nothing where the C library is not glibc.
void use_one_malloc_arena();

}  // namespace eclat::cli
