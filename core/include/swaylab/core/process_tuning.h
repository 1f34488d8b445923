#pragma once
// Process-level allocator tuning for the executables (not used by the library itself).
// The analysis allocates and frees many medium-sized buffers per trial; glibc's default trims the
// heap top back to the kernel and then faults the same pages in again, which cost ~3.5 ms of a
// ~6 ms analysis of a 60-s trial at 100 Hz (measured with perf on this machine). Keeping freed memory
// in the process removes that churn; peak memory is unchanged.
#include <malloc.h>

namespace swaylab {
inline void tuneAllocatorForAnalysis() {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
}
}  // namespace swaylab
