// `swaylab-cli analyze`, without Qt: the command researchers batch over many files, so it runs in
// the lean swaylab-cli process (no Qt, HDF5 or SQLite loaded) unless an input needs HDF5. Files are
// read and analysed in parallel (one worker per core, at most one per file); the output keeps the
// order of the inputs, and the first failing input (in that order) is the error, as before.
#include <atomic>
#include <cstdio>
#include <exception>
#include <thread>

#include "cli_analyze.h"
#include "cli_common.h"
#include "swaylab/storage/results_text.h"
#include "swaylab/storage/sha256.h"

namespace swaylab::cli {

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
            } catch (...) {
                items[i].error = std::current_exception();
            }
        }
    };
    const std::size_t workers = std::min<std::size_t>(n, std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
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
