#pragma once
// The cost maps' buffers, on transparent huge pages. A fresh page costs a fault at first touch:
// the maps of a 1024^2 grid are about 100 MB, 26,000 faults of 4 KiB pages, and on the virtual
// machines this runs on a fresh 4 KiB page costs 10 us or more (2.5-3 ms per MB measured,
// docs/landing-zones.md), which made the first call ten times slower than later ones. Buffers
// of 2 MiB or more are allocated 2 MiB-aligned, in whole 2 MiB pages, and advised onto huge
// pages (madvise(MADV_HUGEPAGE), granted when the kernel's transparent huge pages are
// "madvise" or "always"): 512 times fewer faults. Elsewhere the advice is a no-op.
#include <cstddef>
#include <new>
#include <vector>

namespace sistr::landing {

// Memory for `bytes` (at least 1), on huge pages when large; throws std::bad_alloc.
void* AllocateOnHugePages(std::size_t bytes);
void FreeOnHugePages(void* data) noexcept;

template <typename T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(AllocateOnHugePages(n * sizeof(T))); }
    void deallocate(T* data, std::size_t) noexcept { FreeOnHugePages(data); }
    friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

// A per-cell (or per-window) map of a grid.
template <typename T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace sistr::landing
