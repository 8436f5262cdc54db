// Process-wide allocator settings for the programs that mesh (featc and the
// benchmarks, which must time what featc does).
#pragma once

namespace featc::session {

// Keeps freed memory in the heap for reuse instead of giving it back to the
// kernel, and puts the heap on transparent huge pages. Call once, first
// thing in main.
void setUpHeapForMeshing();

}  // namespace featc::session
