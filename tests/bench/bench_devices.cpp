// Ring-buffer throughput (one producer thread, one consumer pulling everything that is there).
#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>

#include <fstream>
#include <sstream>
#include "swaylab/devices/c3d_reader.h"
#include "swaylab/devices/c3d_writer.h"
#include "swaylab/devices/reader.h"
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

// Import of a 10 MB C3D file (6 float channels at 1000 Hz, 437 s, one type-2 plate) written by the
// project's own writer: parsing from memory, and the whole read from disk into a Recording.
static const std::string& tenMegabyteC3d() {
    static const std::string bytes = [] {
        C3dWriteSpec w;
        w.point_rate_hz = 100;
        w.analog_per_frame = 10;
        w.labels = {"FX1", "FY1", "FZ1", "MX1", "MY1", "MZ1"};
        w.units = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
        const std::size_t n = 437000;
        w.analog.assign(6, Series(n));
        for (std::size_t i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) / 1000.0;
            w.analog[0][i] = std::sin(t);
            w.analog[1][i] = std::cos(t);
            w.analog[2][i] = 700.0 + std::sin(3 * t);
            w.analog[3][i] = 5000.0 * std::sin(0.5 * t);
            w.analog[4][i] = 7000.0 * std::cos(0.4 * t);
            w.analog[5][i] = 10.0;
        }
        w.plates = {{{1, 2, 3, 4, 5, 6},
                     {{250, -250, 0}, {-250, -250, 0}, {-250, 250, 0}, {250, 250, 0}},
                     {0, 0, -40}}};
        return writeC3d(w);
    }();
    return bytes;
}

static void BM_C3dParse10MB(benchmark::State& st) {
    const std::string& b = tenMegabyteC3d();
    for (auto _ : st) benchmark::DoNotOptimize(parseC3d(b, "bench.c3d").plates.size());
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(b.size()));
    st.counters["MB"] = static_cast<double>(b.size()) / 1e6;
}
BENCHMARK(BM_C3dParse10MB)->Unit(benchmark::kMillisecond);

static void BM_C3dReadFile10MB(benchmark::State& st) {
    const std::string path = "/tmp/swaylab-bench-10mb.c3d";
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        std::fwrite(tenMegabyteC3d().data(), 1, tenMegabyteC3d().size(), f);
        std::fclose(f);
    }
    for (auto _ : st) benchmark::DoNotOptimize(readC3d(path, ReadOptions{}).samples());
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) *
                         static_cast<std::int64_t>(tenMegabyteC3d().size()));
    std::remove(path.c_str());
}
BENCHMARK(BM_C3dReadFile10MB)->Unit(benchmark::kMillisecond);

// A 60-s BDS trial as text (9 columns, 6000 rows, ~0.5 MB): ../shared/data/bds/BDS00001.txt when
// present, else the same layout written here with 6-decimal values.
static const std::string& bdsText() {
    static const std::string text = [] {
        for (const char* p : {"../shared/data/bds/BDS00001.txt", "../../shared/data/bds/BDS00001.txt",
                              "../../../shared/data/bds/BDS00001.txt"}) {
            std::ifstream in(p, std::ios::binary);
            if (in) {
                std::ostringstream ss;
                ss << in.rdbuf();
                return ss.str();
            }
        }
        std::string t = "Time[s]\tFx[N]\tFy[N]\tFz[N]\tMx[Nm]\tMy[Nm]\tMz[Nm]\tCOPx[cm]\tCOPy[cm]\n";
        char line[256];
        for (int i = 1; i <= 6000; ++i) {
            const double u = 0.01 * i;
            std::snprintf(line, sizeof line, "%.3f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\n", u,
                          -1.6 + std::sin(u), -3.7 + std::cos(u), 539.0 + std::sin(3 * u),
                          5.38 + std::sin(0.5 * u), 43.06 + std::cos(0.4 * u), -0.57,
                          -7.98 + 0.1 * std::sin(u), 0.99 + 0.1 * std::cos(u));
            t += line;
        }
        return t;
    }();
    return text;
}

static void BM_BdsTextParse(benchmark::State& st) {
    const std::string& t = bdsText();
    for (auto _ : st) benchmark::DoNotOptimize(parseDelimitedText(t, "bench.txt", {}).samples());
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(t.size()));
}
BENCHMARK(BM_BdsTextParse)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
