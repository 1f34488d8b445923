// The full measure set of one trial, single-threaded: COP measures, all COM estimators with their
// measures, and (where present) IMU sway. Inputs from the simulator (seed 1, eo-firm).
#include <benchmark/benchmark.h>

#include <complex>
#include <vector>

#include "swaylab/core/analysis.h"
#include "swaylab/core/dsp.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;

static void BM_FullMeasureSet(benchmark::State& st) {
    SimulationParams p;
    p.duration_s = static_cast<double>(st.range(0));
    p.fp_rate_hz = static_cast<double>(st.range(1));
    p.imu = st.range(2) != 0;
    p.imu_rate_hz = 100;
    const Recording rec = simulate(p);
    AnalysisOptions o;
    o.all_com_methods = st.range(3) != 0;
    for (auto _ : st) {
        TrialResult r = analyze(rec, o);
        benchmark::DoNotOptimize(r.measures.size());
    }
    st.counters["samples"] = static_cast<double>(rec.samples());
}
// duration [s], plate rate [Hz], IMU, every COM method
BENCHMARK(BM_FullMeasureSet)
    ->Args({60, 100, 0, 0})
    ->Args({60, 1000, 0, 0})
    ->Args({60, 100, 1, 0})
    ->Args({60, 1000, 1, 0})
    ->Args({60, 100, 1, 1})
    ->Args({60, 1000, 1, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullMeasureSet)
    ->Args({30, 100, 0, 0})
    ->Args({300, 100, 0, 0})
    ->Args({600, 100, 0, 0})
    ->Args({30, 1000, 0, 0})
    ->Args({300, 1000, 0, 0})
    ->Args({600, 1000, 0, 0})
    ->Unit(benchmark::kMillisecond);

// One real transform (forward) of the lengths the analysis uses: Welch segments of 60-s trials at
// 100 Hz (3000) and 1000 Hz (30000), diffusion correlations (7200 and 72000), and a length with a
// large prime factor (2·1009).
static void BM_RealFft(benchmark::State& st) {
    const auto n = static_cast<std::size_t>(st.range(0));
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(0.01 * static_cast<double>(i * i % 977));
    std::vector<std::complex<double>> X;
    for (auto _ : st) {
        dsp::realFft(x, X);
        benchmark::DoNotOptimize(X.data());
    }
}
BENCHMARK(BM_RealFft)->Arg(3000)->Arg(7200)->Arg(30000)->Arg(72000)->Arg(2018)->Unit(benchmark::kMicrosecond);

static void BM_Simulate(benchmark::State& st) {
    SimulationParams p;
    p.duration_s = 60;
    p.fp_rate_hz = 1000;
    p.imu_rate_hz = 200;
    for (auto _ : st) benchmark::DoNotOptimize(simulate(p).samples());
}
BENCHMARK(BM_Simulate)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
