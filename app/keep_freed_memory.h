#pragma once
// llvmpipe allocates and frees several MB of vertex and tile data per frame. glibc
// hands such blocks back to the kernel at once, and faulting them in again dominated
// rendering in a VM, where page faults are slow: the editor paused with 1,000 aircraft
// spent 20 ms a frame on it, the demo video took 38 s instead of 17. Keep freed memory
// mapped: blocks up to 32 MB come from the heap, which is trimmed only past 512 MB of
// free memory at its top. Called first thing in main, before any allocation.
#include <malloc.h>

namespace sidestep::app {

inline void keep_freed_memory_mapped() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace sidestep::app
