#include "assets/buffer_memory.hpp"

#include <atomic>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace eclat {

namespace {
// set_unwritten_byte_fill's byte, or -1: none.
std::atomic<int> unwritten_fill{-1};

// Below this, a system call costs about what the faults it saves do.
constexpr std::size_t kWorthAdvice = std::size_t{256} << 10;

std::uintptr_t page_size() {
#if defined(__linux__)
    static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    return page;
#else
    return 4096;
#endif
}

// Calls madvise(advice) on the `align`-aligned part of [data, data + bytes), if any.
void advise(void* data, std::size_t bytes, std::uintptr_t align, int advice) {
#if defined(__linux__)
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + align - 1) & ~(align - 1);
    const std::uintptr_t last = (begin + bytes) & ~(align - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, advice);  // advice: failure is harmless
#else
    (void)data, (void)bytes, (void)align, (void)advice;
#endif
}

// The pages of a `size`-byte buffer about to be written: see allocate_bytes.
template <typename Bytes>
void allocate_resident(Bytes& bytes, std::size_t size) {
    Bytes().swap(bytes);
    if (size >= kWorthAdvice) {
        bytes.reserve(size);  // allocated, not yet touched
#if defined(MADV_HUGEPAGE)
        // Two huge pages at least, or the partial ones at the ends leave little inside.
        constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
        if (size >= 2 * kHuge) advise(bytes.data(), size, kHuge, MADV_HUGEPAGE);
#endif
#if defined(MADV_POPULATE_WRITE)
        // Also the 4 KiB pages at the ends of a huge-page buffer (up to 2 MiB each).
        advise(bytes.data(), size, page_size(), MADV_POPULATE_WRITE);
#endif
    }
    bytes.resize(size);  // ByteBuffer: no write; std::vector: zeroes
}
}  // namespace

void allocate_bytes(std::vector<std::uint8_t>& bytes, std::size_t size) { allocate_resident(bytes, size); }

void allocate_bytes(ByteBuffer& bytes, std::size_t size) {
    allocate_resident(bytes, size);
    if (const int fill = unwritten_fill.load(std::memory_order_relaxed); fill >= 0 && size > 0)
        std::memset(bytes.data(), fill, size);
}

void set_unwritten_byte_fill(std::optional<std::uint8_t> byte) {
    unwritten_fill.store(byte ? int{*byte} : -1, std::memory_order_relaxed);
}

void discard_pages(void* data, std::size_t bytes) {
#if defined(MADV_DONTNEED)
    if (data && bytes >= kWorthAdvice) advise(data, bytes, page_size(), MADV_DONTNEED);
#else
    (void)data, (void)bytes;
#endif
}

}  // namespace eclat
