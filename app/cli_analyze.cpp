// `swaylab-cli analyze`, without Qt: the command researchers batch over many files, so it runs in
// the lean swaylab-cli process (no Qt, HDF5 or SQLite loaded) unless an input needs HDF5. Files are
// read and analysed in parallel (one worker per core, at most one per file); the output keeps the
// order of the inputs, and the first failing input (in that order) is the error, as before.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <functional>
#include <thread>
#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

#include "cli_analyze.h"
#include "cli_common.h"
#include "swaylab/core/cpu_features.h"
#include "swaylab/core/process_tuning.h"
#include "swaylab/storage/results_text.h"
#include "swaylab/storage/sha256.h"

namespace swaylab::cli {
namespace {

// Runs `fn` on up to `most` threads, the calling one included, one per CPU of the process' affinity
// set (`taskset`, a container's cpuset; hardware_concurrency() does not see it, and two workers on
// one allowed CPU only take turns in 4-ms slices), and returns when all have returned.
//
// Linux places a new thread on its parent's CPU and moves it only at a later load balance; with the
// parent busy too, the two share that CPU in 4-ms slices meanwhile (seen here: the second worker
// began 3-4 ms late in about half of the runs, a quarter of a six-trial `analyze`). So each new
// worker starts on another CPU of the process' affinity set (pthread attribute, in effect before it
// first runs) and then widens its own affinity back to the whole set, so the scheduler may still move
// it later. Where that fails (another OS, a restricted set), plain threads. Each worker's malloc
// arena gets huge pages (process_tuning.h).
void runOnCores(std::size_t most, const std::function<void()>& fn) {
#ifdef __linux__
    struct Start {
        const std::function<void()>* fn;
        cpu_set_t all;
    };
    Start start{&fn, {}};
    if (sched_getaffinity(0, sizeof start.all, &start.all) == 0) {
        const std::size_t count = std::min<std::size_t>(most, std::max(1, CPU_COUNT(&start.all)));
        const int here = sched_getcpu();
        std::vector<int> others;
        for (int c = 0; c < CPU_SETSIZE; ++c)
            if (CPU_ISSET(c, &start.all) && c != here) others.push_back(c);
        auto body = [](void* arg) -> void* {
            auto* s = static_cast<Start*>(arg);
            (void)pthread_setaffinity_np(pthread_self(), sizeof s->all, &s->all);
            adviseThreadHeapForShortRun();
            (*s->fn)();  // the workers catch their own exceptions
            return nullptr;
        };
        std::vector<pthread_t> threads;
        for (std::size_t w = 1; w < count; ++w) {
            pthread_attr_t attr;
            pthread_attr_init(&attr);
            if (!others.empty()) {
                cpu_set_t one;
                CPU_ZERO(&one);
                CPU_SET(others[(w - 1) % others.size()], &one);
                pthread_attr_setaffinity_np(&attr, sizeof one, &one);
            }
            pthread_t t;
            int rc = pthread_create(&t, &attr, body, &start);
            pthread_attr_destroy(&attr);
            if (rc != 0) rc = pthread_create(&t, nullptr, body, &start);  // e.g. that CPU not allowed
            if (rc == 0) threads.push_back(t);
        }
        fn();
        for (pthread_t t : threads) pthread_join(t, nullptr);
        return;
    }
#endif
    const std::size_t count = std::min<std::size_t>(most, cpu::usableCpuCount());
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < count; ++w)
        pool.emplace_back([&fn] {
            adviseThreadHeapForShortRun();
            fn();
        });
    fn();
    for (auto& t : pool) t.join();
}

}  // namespace

int cmdAnalyze(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::printf(
            "Usage: swaylab-cli analyze IN... [--height-cm H] [--mass-kg M] [--imu-height-cm H] [--json]\n"
            "                           [--com-estimators all|default] [input options] [conventions]\n"
            "Prints the measures of each recording (--json: the documented JSON document).\n"
            "--com-estimators all (default): the measures of every COM estimator (com_<method>.*) besides\n"
            "                 com.* (the --com-method one); default: com.* only\n\n%s\n%s",
            kReaderHelp, kConventionHelp);
        return 0;
    }
    const auto p = parse("analyze", args,
                         join(readerOptions(), subjectOptions(), scopeOptions(), conventionOptions(),
                              std::vector<OptionSpec>{{"json", false}}));
    if (p.positional.empty()) throw UsageError("analyze: give at least one input file");
    const ReadOptions ro = readOptionsFrom(p);
    const AnalysisOptions ao = analysisOptionsFrom(p);
    const bool json = p.has("json");
    const std::size_t n = p.positional.size();

    struct Item {
        std::string text;  // JSON object or table
        std::exception_ptr error;
        bool handOver = false;  // the input needs swaylab-cli-full (NeedsFullCli)
    };
    std::vector<Item> items(n);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        FileBuffer buffer;  // per worker, reused for every file it reads
        for (std::size_t i = next++; i < n; i = next++) {
            const std::string& in = p.positional[i];
            try {
                // The digest of the bytes as they are parsed (read once, each block while in cache);
                // formats read by their own reader (C3D) hash the file.
                Sha256 digest;
                bool digested = false;
                const Recording rec = readRecording(
                    in, ro, buffer, [&](std::string_view b) { digest.update(b.data(), b.size()); }, digested);
                const TrialResult r = analyze(rec, ao);
                const std::string sha = digested ? toHex(digest.finish()) : fileSha256Hex(in);
                items[i].text = json ? trialResultJsonText(in, sha, r, 4) : tableText(in, r);
            } catch (const NeedsFullCli&) {
                items[i].handOver = true;
            } catch (...) {
                items[i].error = std::current_exception();
            }
        }
    };
    runOnCores(n, work);
    for (std::size_t i = 0; i < n; ++i)  // before any error: the full program reports those
        if (items[i].handOver) throw NeedsFullCli{p.positional[i]};
    for (const auto& it : items)
        if (it.error) std::rethrow_exception(it.error);

    std::string out;
    if (json) {
        out = "{\n    \"trials\": [";
        for (std::size_t i = 0; i < n; ++i) {
            out += i ? ",\n        " : "\n        ";
            out += items[i].text;
        }
        out += "\n    ]\n}\n";
    } else {
        for (const auto& it : items) out += it.text;
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
}

}  // namespace swaylab::cli
