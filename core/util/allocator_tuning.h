// Process-wide malloc policy for programs that process large images. OpenCV
// allocates and frees band-sized buffers (megabytes) for every filter call;
// with glibc's defaults each one is a fresh mmap and every page faults in
// again, which cost a third of word extraction's time. Programs (not the
// library) call this once at start-up.
#pragma once

namespace curio {

void keep_large_allocations_in_heap();

}  // namespace curio
