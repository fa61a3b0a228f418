#pragma once
// The big buffers of a load (decoded images, mip levels, glTF buffers, mesh arrays): allocated
// so that their first touch is cheap, released so that their pages really go back.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace eclat {

// Replaces `bytes` with `size` zeroed bytes (what it held is dropped), with its pages made
// resident up front: on the VMs we run on a 4 KiB page fault costs ~15-25 µs, so first-touching
// a decoded 2048² RGBA image page by page (4096 faults) took ~65-100 ms, more than decoding it.
// From 4 MiB the buffer is advised onto transparent huge pages (~2 ms for 16 MiB); from
// 256 KiB its pages are populated in one call (MADV_POPULATE_WRITE, about half the cost of
// faulting them). Only advice: where the kernel lacks either, this is a plain allocation.
void allocate_bytes(std::vector<std::uint8_t>& bytes, std::size_t size);

// Hands the whole pages inside [data, data + bytes) back to the system now; their contents
// become zero. For memory about to be freed: free() alone often keeps it resident, since glibc
// keeps chunks below its mmap threshold (which rises to 32 MiB as big buffers are freed) in
// its arenas, so RSS would not fall as CPU copies are released.
void discard_pages(void* data, std::size_t bytes);

// Frees `v` and its pages (discard_pages), leaving it empty with no capacity.
template <typename T>
void release_buffer(std::vector<T>& v) {
    discard_pages(v.data(), v.capacity() * sizeof(T));
    std::vector<T>().swap(v);
}

}  // namespace eclat
