#include "cli/allocator.hpp"

#include <malloc.h>

namespace featc::cli {

// The mesher allocates and frees arrays the size of the mesh again and again
// (a Delaunay triangulation per VTM iteration, the tets of each stage).
// glibc maps such blocks afresh and unmaps them when freed, and trims the
// heap's top, so every new one faults its pages in again. A full mesh of
// 100,000 nodes took 149,000 page faults; with the blocks up to 32 MB taken
// from the heap and the heap kept, it takes 25,000 and 15-19 % less time
// (for 9 % more peak memory). Larger blocks are still mapped on their own.
void keepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace featc::cli
