#include "sistr/landing/huge_page_buffer.hpp"

#include <sys/mman.h>

#include <cstdlib>

namespace sistr::landing {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}  // namespace

void* AllocateOnHugePages(std::size_t bytes) {
    void* data = nullptr;
    if (bytes < kHugePage) {
        data = std::malloc(bytes == 0 ? 1 : bytes);
    } else {
        const std::size_t whole = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        data = std::aligned_alloc(kHugePage, whole);
#ifdef MADV_HUGEPAGE
        // A hint: refused (no huge pages, an old kernel), the memory is ordinary pages.
        if (data != nullptr) madvise(data, whole, MADV_HUGEPAGE);
#endif
    }
    if (data == nullptr) throw std::bad_alloc();
    return data;
}

void FreeOnHugePages(void* data) noexcept { std::free(data); }

}  // namespace sistr::landing
