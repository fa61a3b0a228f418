#pragma once
// A byte vector whose resize() leaves the new bytes unwritten, for buffers a decoder fills
// completely (decoded images and their mip levels). std::vector<std::uint8_t>::resize() writes
// a zero into every new byte: for a buffer allocate_bytes() has just made resident (zeroed by
// the kernel) and a decoder then overwrites, that was a second pass over tens of MiB per load.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace eclat {

// std::allocator, except that constructing an element with no arguments default-initialises it
// (for a byte: no write) instead of value-initialising it (a zero). Every other construction,
// copies and assign(n, value) included, is std::allocator's.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
    using value_type = T;
    template <typename U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };

    DefaultInitAllocator() noexcept = default;
    template <typename U>
    DefaultInitAllocator(const DefaultInitAllocator<U>& other) noexcept : std::allocator<T>(other) {}

    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        std::construct_at(p, std::forward<Args>(args)...);
    }
};

// Bytes whose resize(n) does not write them: whoever grows one writes every new byte itself.
using ByteBuffer = std::vector<std::uint8_t, DefaultInitAllocator<std::uint8_t>>;

// The same bytes as a plain byte vector (tests compare decoded pixels with expected vectors).
inline bool operator==(const ByteBuffer& a, const std::vector<std::uint8_t>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

}  // namespace eclat
