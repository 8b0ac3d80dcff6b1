// Large allocations on transparent huge pages (the program's global operator new).
//
// The per-grain arrays of a large collision (2 x 250,000 grains: 12 MB each)
// and the pair lists are read at random where a pair's partner is far away in
// memory; with 4 KiB pages every such read can also miss the TLB. Allocations
// from 4 MiB up are therefore 2 MiB-aligned and marked MADV_HUGEPAGE, which
// the kernel honours when transparent huge pages are set to "madvise" (as on
// Debian) or "always"; elsewhere the hint is ignored and nothing changes.
// Measured (2 x 250,000 grains, 300 steps, interleaved runs): one thread +3 %,
// two threads +6 %. Smaller allocations go to malloc as before. Not in
// sanitizer builds (app/CMakeLists.txt): their runtimes replace operator new.
#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;  // 2 MiB
constexpr std::size_t kLarge = std::size_t{4} << 20;     // allocations from 4 MiB up

void* allocate(std::size_t size) {
  if (size >= kLarge) {
    const std::size_t rounded = (size + kHugePage - 1) / kHugePage * kHugePage;
    if (void* p = std::aligned_alloc(kHugePage, rounded)) {
      madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without huge pages the memory is still good
      return p;
    }
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
