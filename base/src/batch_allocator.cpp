#include "kicklab/base/batch_allocator.h"

#include <malloc.h>

namespace kicklab::base {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // 32 MiB is glibc's largest mmap threshold on 64-bit systems (mallopt refuses more).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace kicklab::base
