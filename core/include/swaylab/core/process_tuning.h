#pragma once
// Process-level allocator tuning for the executables (not used by the library itself).
// The analysis allocates and frees many medium-sized buffers per trial; glibc's default trims the
// heap top back to the kernel and then faults the same pages in again, which cost ~3.5 ms of a
// ~6 ms analysis of a 60-s trial at 100 Hz (measured with perf on this machine). Keeping freed memory
// in the process removes that churn; peak memory is unchanged.
//
// First touches still fault page by page (4 KiB each); on a virtual machine a fault costs ~20 µs,
// so a short-lived `swaylab-cli analyze` spent more time in faults than in the analysis (969 faults
// for one 60-s trial). tuneHeapForShortRun() reserves the heap top once and asks for transparent huge
// pages on it: memory is still only allocated where it is touched, but 2 MiB at a time.
//
// For that the heap must start on a 2-MiB boundary, and nothing in it may be touched before the
// advice: a 2-MiB range with one 4-KiB page already present is never given a huge page at fault time.
// So the program break is first moved to 4 KiB below a boundary; malloc's header for the reserve
// lands in that page, and everything from the boundary on is advised before its first touch. (With
// the reserve misaligned, the first 1.6 MiB of the heap, 40 % of an analysis' working set, faulted in
// 4-KiB pages: 444 faults for six BDS trials instead of 78.)
//
// Worker threads get their own malloc arena (glibc's default): with one arena for all threads, the
// two workers of `analyze` waited on its lock and wrote to each other's cache lines, and each trial
// took ~20 % longer than with an arena per thread. A thread's arena is a 64-MiB-aligned mapping that
// glibc grows by mprotect; adviseThreadHeapForShortRun() asks for huge pages on it from its second
// 2-MiB range on (the first holds the arena's header, already touched) and parks a 2-MiB block over
// that first range, so the thread's buffers start on a fresh huge page. Without this, a worker's
// first trial faulted ~500 4-KiB pages (+2.5 ms).
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace swaylab {
inline void tuneAllocatorForAnalysis() {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
}

/// For short command-line runs: a `reserve_bytes` heap top with MADV_HUGEPAGE for the main thread's
/// arena (worker threads: adviseThreadHeapForShortRun). Harmless where THP is unavailable.
inline void tuneHeapForShortRun(std::size_t reserve_bytes = std::size_t{48} << 20) {
    tuneAllocatorForAnalysis();
    constexpr std::uintptr_t huge = std::uintptr_t{2} << 20, page = 4096;
    const auto brk0 = reinterpret_cast<std::uintptr_t>(sbrk(0));
    if (brk0 != static_cast<std::uintptr_t>(-1)) {
        // malloc treats the moved break as foreign memory and starts its heap top after it.
        const auto start = ((brk0 + page + huge - 1) & ~(huge - 1)) - page;
        if (start > brk0) (void)sbrk(static_cast<intptr_t>(start - brk0));
    }
    void* p = std::malloc(reserve_bytes);
    if (!p) return;
    const auto b = (reinterpret_cast<std::uintptr_t>(p) + huge - 1) & ~(huge - 1);
    const auto e = (reinterpret_cast<std::uintptr_t>(p) + reserve_bytes) & ~(huge - 1);
    if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
    std::free(p);  // stays in the heap (M_TRIM_THRESHOLD), now backed by huge pages when touched
}

/// Called first thing in a worker thread of a short run (see above). Does nothing for memory of the
/// main arena (the program break's heap), e.g. when glibc has no arena to spare.
inline void adviseThreadHeapForShortRun() {
    constexpr std::uintptr_t heapMax = std::uintptr_t{64} << 20;  // glibc's HEAP_MAX_SIZE, 64-bit
    constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
    void* p = std::malloc(64);  // attaches this thread to its arena
    if (!p) return;
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    const auto brk = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const bool mainArena =
        brk != static_cast<std::uintptr_t>(-1) && at < brk && brk - at < (std::uintptr_t{1} << 32);
    const auto heap = at & ~(heapMax - 1);
    if (!mainArena && at - heap < huge / 2) {
        madvise(reinterpret_cast<void*>(heap + huge), heapMax - huge, MADV_HUGEPAGE);
        // Never freed: untouched beyond its header, it costs no memory (and the arena outlives the
        // thread anyway).
        [[maybe_unused]] static thread_local void* volatile parked;
        parked = std::malloc(huge);
    }
    std::free(p);
}
}  // namespace swaylab
