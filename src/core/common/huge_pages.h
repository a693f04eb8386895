#pragma once
// Filling hundreds of MB of fresh memory costs one page fault per 4 KiB page: on a virtual
// machine a third of a session read. Transparent huge pages (2 MiB) make that 512 times fewer;
// with THP in its usual "madvise" mode they must be asked for. Only whole 2 MiB pages inside
// the buffer are advised, so the untouched tail of a reservation stays free. A hint: nothing
// happens where the system has no THP.

#include <cstddef>
#include <cstdint>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace geste {

inline void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace geste
