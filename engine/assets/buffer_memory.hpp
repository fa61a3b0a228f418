#pragma once
// The big buffers of a load (decoded images, mip levels, glTF buffers, mesh arrays): allocated
// so that their first touch is cheap, released so that their pages really go back.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "assets/byte_buffer.hpp"

namespace eclat {

// Replaces `bytes` with `size` bytes (what it held is dropped), with its pages made resident up
// front: on the VMs we run on a 4 KiB page fault costs ~15-25 µs, so first-touching a decoded
// 2048² RGBA image page by page (4096 faults) took ~65-100 ms, more than decoding it. From
// 4 MiB the buffer is advised onto transparent huge pages (~2 ms for 16 MiB); from 256 KiB its
// pages are populated in one call (MADV_POPULATE_WRITE, about half the cost of faulting them).
// Only advice: where the kernel lacks either, this is a plain allocation.
//
// A std::vector<std::uint8_t> comes back zeroed (resize() writes every byte: tinygltf's
// buffers, whose type is tinygltf's). A ByteBuffer comes back unwritten: its contents are
// unspecified (zero where the pages are fresh from the kernel, a freed block's old bytes where
// malloc reuses one), so its caller must write every byte; the decoders and the mip chain do.
void allocate_bytes(std::vector<std::uint8_t>& bytes, std::size_t size);
void allocate_bytes(ByteBuffer& bytes, std::size_t size);

// For tests: while set, allocate_bytes(ByteBuffer&) fills what it hands out with `byte`, standing
// for whatever an unwritten buffer may hold, so a decoder that leaves a byte unwritten gives
// different pixels under two fills. Unset (the default), it writes nothing. Process-wide.
void set_unwritten_byte_fill(std::optional<std::uint8_t> byte);

// Hands the whole pages inside [data, data + bytes) back to the system now; their contents
// become zero. For memory about to be freed: free() alone often keeps it resident, since glibc
// keeps chunks below its mmap threshold (which rises to 32 MiB as big buffers are freed) in
// its arenas, so RSS would not fall as CPU copies are released.
void discard_pages(void* data, std::size_t bytes);

// Frees `v` and its pages (discard_pages), leaving it empty with no capacity.
template <typename T, typename Allocator>
void release_buffer(std::vector<T, Allocator>& v) {
    discard_pages(v.data(), v.capacity() * sizeof(T));
    std::vector<T, Allocator>().swap(v);
}

}  // namespace eclat
