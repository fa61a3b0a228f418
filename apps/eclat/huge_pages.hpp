#pragma once
// Large allocations on transparent huge pages for the verbs that touch hundreds of MiB once.
//
// A cold `eclat render DamagedHelmet.glb` touches ~250 MiB of fresh memory (decoded images, mip
// chains, llvmpipe's texture storage, which Mesa zero-fills, and render targets): ~63,000 page
// faults of 4 KiB, about 40 % of the process's CPU time on this VM. glibc's malloc puts its
// mmap()ed chunks on transparent huge pages when the tunable glibc.malloc.hugetlb=1 is set, and
// Mesa allocates through malloc, so one switch covers our buffers and the driver's. Tunables are
// read only when a process starts, hence the re-exec.
namespace eclat::cli {

// Re-executes this program (/proc/self/exe, the same argv) with glibc.malloc.hugetlb=1 added to
// GLIBC_TUNABLES, when the kernel's THP mode is "madvise" (with "always" malloc already gets
// them, with "never" there is nothing to gain) and neither the user's GLIBC_TUNABLES names the
// tunable nor ECLAT_HUGE_PAGES=0 is set. In the re-executed process it puts GLIBC_TUNABLES back
// as the user had it (for any program started from here) and returns. Returns also when
// the exec fails: the verb then runs as it would have.
void reexec_with_huge_pages(char** argv);

// MiB of this process's anonymous memory on huge pages now (/proc/self/smaps_rollup), 0 where
// unknown: the evidence `eclat render --timings` prints.
double anon_huge_pages_mib();

}  // namespace eclat::cli
