#include "core/util/allocator_tuning.h"

#include <malloc.h>

namespace curio {

void keep_large_allocations_in_heap() {
  // Serve blocks up to 256 MiB from the heap and keep up to 512 MiB of freed
  // memory there instead of returning it to the kernel after every free.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace curio
