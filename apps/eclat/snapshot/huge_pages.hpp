#pragma once
// Transparent huge pages for the snapshot workers' heaps. Most of a worker's CPU time on a new
// file went to first touches of fresh memory: llvmpipe zeroes each texture's storage, which
// malloc takes from newly mapped pages, and on this kind of VM each 4 KiB page fault costs
// ~15-25 µs (bench/README.md, "Snapshot batches"). glibc's malloc advises its mappings onto
// huge pages (one fault per 2 MiB) only when the tunable glibc.malloc.hugetlb=1 was set when
// the process started, and workers are forked from the runner, so the runner re-executes
// itself once with the tunable added.
namespace eclat::cli {

// Re-executes this process (same arguments, same environment plus GLIBC_TUNABLES'
// glibc.malloc.hugetlb=1) unless GLIBC_TUNABLES already names glibc.malloc.hugetlb (set by the
// user, =0 to keep 4 KiB pages, or by the re-exec itself) or the kernel's transparent huge pages
// are off. Returns only when it did not re-execute (or the exec failed: the run goes on as is).
void reexec_with_huge_page_heap();

}  // namespace eclat::cli
