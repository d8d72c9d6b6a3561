#pragma once
// How a batch command's allocator treats freed memory (issue 28).

namespace kicklab::base {

/// Asks the C library's allocator to keep freed blocks of up to 32 MiB (and up to 256 MiB of
/// free heap) for reuse instead of handing them back to the kernel at once. A batch command that
/// builds one index after another of the same size (a log's, a video's) then reuses the same
/// pages: by default glibc unmaps each freed block over its dynamic threshold, and every page of
/// the next one is faulted in again, which costs microseconds per page on a virtual machine.
/// Peak memory is unchanged; what is freed stays resident until the process ends or the free
/// heap exceeds 256 MiB. Call once, early in main(), before any thread starts. Without glibc's
/// allocator (e.g. under AddressSanitizer) it does nothing.
void keepFreedMemoryForReuse();

}  // namespace kicklab::base
