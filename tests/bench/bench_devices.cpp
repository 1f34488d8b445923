// Ring-buffer throughput (one producer thread, one consumer pulling everything that is there).
#include <benchmark/benchmark.h>

#include <atomic>
#include <thread>

#include "swaylab/devices/ring_buffer.h"

using namespace swaylab;

static void BM_RingBufferThroughput(benchmark::State& st) {
    const std::size_t samplesPerBlock = static_cast<std::size_t>(st.range(0));
    std::uint64_t blocks = 0;
    for (auto _ : st) {
        BlockRingBuffer rb(512);
        const std::uint64_t total = 20000;
        std::atomic<bool> done{false};
        std::thread prod([&] {
            for (std::uint64_t i = 0; i < total; ++i) {
                SampleBlock b;
                b.data.plates.resize(1);
                b.data.plates[0].fz.assign(samplesPerBlock, 700.0);
                rb.push(std::move(b));
            }
            done.store(true);
        });
        std::uint64_t got = 0;
        while (!done.load() || rb.size() > 0) got += rb.pullAll().size();
        prod.join();
        blocks += total;
        benchmark::DoNotOptimize(got);
    }
    st.counters["blocks/s"] = benchmark::Counter(static_cast<double>(blocks), benchmark::Counter::kIsRate);
    st.counters["samples/s"] =
        benchmark::Counter(static_cast<double>(blocks * samplesPerBlock), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RingBufferThroughput)->Arg(20)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
