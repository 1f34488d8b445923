// `swaylab-cli analyze`: the command researchers batch over many files. Files are read and analysed
// on the process' one thread pool (QThreadPool::globalInstance); the output keeps the order of the
// inputs, and the first failing input (in that order) is the error.
#include <QtConcurrent/QtConcurrentMap>
#include <cstdio>
#include <exception>
#include <new>
#include <optional>
#include <stdexcept>

#include "cli_analyze.h"
#include "cli_common.h"
#include "swaylab/core/feature_names.h"
#include "swaylab/core/measure_catalog.h"
#include "swaylab/storage/results_json.h"
#include "swaylab/storage/results_text.h"
#include "swaylab/storage/work_pool.h"

namespace swaylab::cli {

int cmdAnalyze(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::printf(
            "Usage: swaylab-cli analyze IN... [--height-cm H] [--mass-kg M] [--imu-height-cm H] [--json]\n"
            "                           [--com-estimators all|default] [input options] [conventions]\n"
            "       swaylab-cli analyze IN --imu IMU_IN [--imu-offset S] [the same options]\n"
            "Prints the measures of each recording (--json: the documented JSON document).\n"
            "--com-estimators all (default): the measures of every COM estimator (com_<method>.*) besides\n"
            "                 com.* (the --com-method one); default: com.* only\n"
            "--feature-names quijoux2021  also each of the 72 features of the Python toolbox of Quijoux et\n"
            "                 al. (2021) under its own name, in its units (cm, Hz, s, deg): with --preset\n"
            "                 quijoux2021 (its raw pipeline), or with --resample 25 --resample-method "
            "swarii\n"
            "                 --lowpass 10 besides (its paper's pipeline); refused under other "
            "conventions\n\n"
            "%s\n%s\n%s",
            kReaderHelp, kImuFileHelp, kConventionHelp);
        return 0;
    }
    const auto p =
        parse("analyze", args,
              join(readerOptions(), subjectOptions(), scopeOptions(), conventionOptions(), imuFileOptions(),
                   std::vector<OptionSpec>{{"json", false}, {"feature-names", true}}));
    if (p.positional.empty()) throw UsageError("analyze: give at least one input file");
    checkImuFileOptions(p, "analyze", p.positional.size());
    const ReadOptions ro = readOptionsFrom(p);
    const AnalysisOptions ao = analysisOptionsFrom(p);
    const bool json = p.has("json");
    const std::string names = p.get("feature-names").value_or("");
    if (!names.empty()) {
        try {
            featureNames(names);
        } catch (const AnalysisError& e) {
            throw UsageError(e.what());
        }
        // Another tool's names on values of other conventions would mislabel them: refused.
        if (const auto differ = featureNameConflicts(names, ao.conventions); !differ.empty()) {
            std::string list;
            for (const auto& d : differ) list += (list.empty() ? "" : ", ") + d;
            throw UsageError("--feature-names " + names + ": the tool's values need --preset " + names +
                             "; these conventions differ from it: " + list);
        }
    }

    struct Item {
        std::string input;
        std::string text;  // JSON object or table
        std::exception_ptr error;
        std::optional<Recording> read;  // HDF5 inputs, read before the parallel part
    };
    std::vector<Item> items;
    for (const auto& in : p.positional) items.push_back({in, {}, {}, {}});
    // An HDF5 file from outside is parsed in a forked child first (storage/hdf5_common.cpp). A fork
    // while other threads allocate can leave the child a lock that is never released (seen under
    // AddressSanitizer: a 30-s hang, then a valid file refused), so the HDF5 inputs are read here,
    // on this thread alone, and only the rest in parallel.
    for (Item& it : items) {
        bool hdf5 = false;
        try {
            hdf5 = looksHdf5(readFileHead(it.input, 4096));
        } catch (const ReadError&) {  // a folder (a phone export), a missing file: read below
        }
        try {
            if (hdf5 || p.has("imu")) it.read = readRecording(it.input, ro);
            if (p.has("imu")) attachImuFrom(p, *it.read, it.input, ro);  // an HDF5 IMU file: this thread too
        } catch (...) {
            it.error = std::current_exception();
        }
    }
    QtConcurrent::blockingMap(workPool(), items, [&](Item& it) {
        if (it.error) return;
        try {
            const Recording rec = it.read ? std::move(*it.read) : readRecording(it.input, ro);
            it.read.reset();
            const TrialResult r = analyze(rec, ao);
            const std::string sha = fileSha256(QString::fromStdString(it.input)).toStdString();
            it.text = json ? trialResultJsonText(it.input, sha, r, 4, names) : tableText(it.input, r, names);
        } catch (const std::bad_alloc&) {
            it.error = std::make_exception_ptr(
                std::runtime_error(it.input + ": out of memory reading or analysing it (a recording too "
                                              "large for this machine's memory?)"));
        } catch (...) {
            it.error = std::current_exception();
        }
    });
    for (const auto& it : items)
        if (it.error) std::rethrow_exception(it.error);

    std::string out;
    if (json) {
        out = "{\n    \"trials\": [";
        for (std::size_t i = 0; i < items.size(); ++i) {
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

int cmdMeasures(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts(
            "Usage: swaylab-cli measures [--json]\n"
            "Lists every measure analyze computes: its id pattern, SI unit, label, domain and source.");
        return 0;
    }
    const auto p = parse("measures", args, {{"json", false}});
    if (!p.positional.empty()) throw UsageError("measures: no arguments expected");
    std::string out = p.has("json") ? "{\n    \"measures\": [" : "";
    bool first = true;
    for (const MeasureInfo& m : measureCatalog()) {
        const char* signal = m.family == MeasureFamily::Imu   ? "imu"
                             : m.family == MeasureFamily::Los ? "los.<direction>"
                             : m.cop_only                     ? "cop"
                                                              : "cop|com|com_<method>";
        std::string axes = (m.axes & kPerAxis) ? ".ap|.ml" : "";
        if ((m.axes & kPerAxis) && (m.axes & kNoAxis)) axes = "[.ap|.ml]";
        const std::string id = std::string(signal) + "." + m.name + axes;
        if (p.has("json")) {
            out += std::string(first ? "" : ",") + "\n        {\"id\": " + jsonString(id) +
                   ", \"name\": " + jsonString(m.name) + ", \"unit\": " + jsonString(m.unit) +
                   ", \"label\": " + jsonString(m.label) + ", \"domain\": " + jsonString(m.domain) +
                   ", \"citation\": " + jsonString(m.citation) + "}";
        } else {
            char line[512];
            std::snprintf(line, sizeof line, "%-48s %-8s %-10s %s — %s\n", id.c_str(), m.unit, m.domain,
                          m.label, m.citation);
            out += line;
        }
        first = false;
    }
    if (p.has("json")) out += "\n    ]\n}\n";
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
}

}  // namespace swaylab::cli
