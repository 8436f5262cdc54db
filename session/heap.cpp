#include "session/heap.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace featc::session {

namespace {

constexpr int kMiB = 1024 * 1024;
constexpr std::uintptr_t kHugePage = 2 * kMiB;

// A remesh walks the previous mesh's arrays (some 550,000 tets at 100,000
// nodes) once or twice each, in stages that do little per element: there
// the 4 KB pages' faults and TLB misses cost as much as the work. The heap
// grows here once by `reserve` (address space; pages come as they are
// touched), and that part of it is advised onto transparent huge pages,
// which the kernel gives only on request ("madvise" mode). glibc would do
// the same with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, but reads that only
// from the environment at start-up. Beyond the reserve the heap grows as
// usual, on 4 KB pages.
void reserveHeapOnHugePages(int reserve) {
  mallopt(M_TOP_PAD, reserve);
  void* probe = std::malloc(16 * kMiB);  // below the mapping threshold: from the heap, which grows
  if (!probe) return;
  auto from = (reinterpret_cast<std::uintptr_t>(probe) + kHugePage - 1) & ~(kHugePage - 1);
  auto to = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
  if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);  // advice: failing is harmless
  std::free(probe);
}

}  // namespace

// The mesher allocates and frees arrays the size of the mesh again and again
// (a Delaunay triangulation per VTM iteration, the tets of each stage).
// glibc maps such blocks afresh and unmaps them when freed, and trims the
// heap's top, so every new one faults its pages in again. Here blocks up to
// 32 MB come from the heap and the heap is kept; larger blocks are still
// mapped on their own. Far fewer page faults, on huge pages fewer still,
// make meshing and remeshing faster for a little more peak memory
// (docs/decisions/0007).
void setUpHeapForMeshing() {
  mallopt(M_MMAP_THRESHOLD, 32 * kMiB);
  mallopt(M_TRIM_THRESHOLD, 1024 * kMiB);
  reserveHeapOnHugePages(512 * kMiB);
}

}  // namespace featc::session
