#include "cli_common.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "swaylab/core/dsp.h"
#include "swaylab/core/errors.h"
#include "swaylab/core/feature_names.h"
#include "swaylab/core/version.h"
#include "swaylab/devices/clock.h"

namespace swaylab::cli {

bool wantsHelp(const std::vector<std::string>& a) {
    for (const auto& s : a)
        if (s == "--help" || s == "-h") return true;
    return false;
}

std::vector<OptionSpec> readerOptions() {
    return {{"format", true},   {"column", true, true}, {"unit", true, true},   {"rate", true},
            {"imu-axes", true}, {"imu-sensor", true},   {"imu-placement", true}};
}
std::vector<OptionSpec> subjectOptions() {
    return {{"height-cm", true}, {"mass-kg", true}, {"imu-height-cm", true}};
}
std::vector<OptionSpec> scopeOptions() {
    return {{"com-estimators", true}};
}
std::vector<OptionSpec> conventionOptions() {
    std::vector<OptionSpec> v;
    for (const auto& n : Conventions::optionNames()) v.push_back({n, true});
    return v;
}
const char* const kConventionHelp =
    "Conventions (recorded with every result; docs/conventions.md):\n"
    "  --preset bds|prieto1996|quijoux2021  default bds (the conventions of the BDS/PDS norms);\n"
    "                                     quijoux2021: the Python toolbox of Quijoux et al. (2021)\n"
    "  --ellipse prediction|confidence|chi2\n"
    "  --velocity-divisor n|n-1          --moments-ddof 0|1\n"
    "  --mean-frequency-divisor velocity|n|n-1   --area-rate-divisor n|n-1\n"
    "  --centre analysed|recording       position measures from the analysed signal's mean, or from\n"
    "                                     the recording's before --resample and --lowpass\n"
    "  --fractal-dimension diameter|ellipse\n"
    "  --welch-segment S|half            --welch-overlap F   --welch-nfft N|segment|signal\n"
    "  --detrend none|constant|linear    --band FMIN:FMAX\n"
    "  --spectral-integration sum|trapezoid|bins   --power-quantile interpolated|bin\n"
    "  --sda-regions fixed|least-rmse    --sda-diffusion slope|log-intercept   --sda-critical "
    "linear|log-log\n"
    "  --sway-density-radius M           default 0.003 (3 mm)\n"
    "  --duration-limits swaylab|none    null measures below 2 s, 10 s (spectra), 20 s (diffusion)\n"
    "  --lowpass HZ   --lowpass-design effective|scipy   --resample HZ   --resample-method linear|swarii\n"
    "  --trim S   --fz-threshold N\n"
    "  --com-method ip_filter|zero_point|instantaneous|lowpass|imu   --anthropometry breniere|winter\n"
    "  --force-offset mean|none           default mean: the horizontal forces' mean is removed before\n"
    "                                     the zero_point and instantaneous COM (an offset integrated\n"
    "                                     twice drifts as t^2)\n";

const char* const kReaderHelp =
    "Input options:\n"
    "  --format auto|text|c3d|h5|phone   default auto-detected (a folder is a phone export)\n"
    "  --column ROLE=HEADER              map a column to a role (time, fx..mz, cop_ap, cop_ml, acc_*, "
    "gyro_*)\n"
    "  --unit ROLE=UNIT                  unit of a role's column when the header has none\n"
    "  --rate HZ                         sample rate when the file has no time column\n"
    "  --imu-axes AP,ML,V                IMU readers: sensor axes as ap, ml, v (APDM HDF5 default "
    "+x,+y,-z)\n"
    "  --imu-sensor ID                   IMU HDF5: which sensor under /Sensors (default the first)\n"
    "  --imu-placement lower-back|sternum  phone exports (a phyphox or Sensor Logger folder, zip or "
    "CSV):\n"
    "                                    where the phone is worn, top edge up (default lower-back; "
    "docs/phone-placement.md)\n";

const char* const kImuFileHelp =
    "IMU recorded apart from the plate:\n"
    "  --imu IMU_IN                      a trunk IMU file or phone export to analyse with IN's plate\n"
    "                                    (the --imu-* input options apply to it). Placed on the plate by\n"
    "                                    both clocks' Unix times where both files carry them (a Balance\n"
    "                                    Board, a phone, APDM, a Unix-time column), else by first samples;\n"
    "                                    recorded as imu.alignment and imu.offset_s\n"
    "  --imu-offset S                    the IMU's first sample S seconds after the plate's (negative:\n"
    "                                    before), overriding the clocks\n";

std::vector<OptionSpec> imuFileOptions() {
    return {{"imu", true}, {"imu-offset", true}};
}

void checkImuFileOptions(const Parsed& p, const std::string& command, std::size_t inputs) {
    if (p.has("imu-offset") && !p.has("imu"))
        throw UsageError("--imu-offset: give the IMU recording with --imu");
    if (p.has("imu") && inputs != 1)
        throw UsageError(command + ": --imu goes with one input, the plate recording it was worn during");
}

void attachImuFrom(const Parsed& p, Recording& rec, const std::string& in, const ReadOptions& ro) {
    const auto imuPath = p.get("imu");
    if (!imuPath) return;
    ReadOptions io;  // the IMU options apply to the IMU recording, the others to IN
    io.imu_axes = ro.imu_axes;
    io.imu_placement = ro.imu_placement;
    io.imu_sensor = ro.imu_sensor;
    io.max_bytes = ro.max_bytes;
    attachImu(rec, readRecording(*imuPath, io), in, *imuPath, p.number("imu-offset"));
}

ReadOptions readOptionsFrom(const Parsed& p) {
    ReadOptions o;
    if (auto f = p.get("format")) o.format = *f;
    for (const auto& kv : p.all("column")) {
        auto eq = kv.find('=');
        if (eq == std::string::npos) throw UsageError("--column: expected ROLE=HEADER, got '" + kv + "'");
        o.columns[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    for (const auto& kv : p.all("unit")) {
        auto eq = kv.find('=');
        if (eq == std::string::npos) throw UsageError("--unit: expected ROLE=UNIT, got '" + kv + "'");
        o.units[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    o.rate_hz = p.number("rate");
    if (auto a = p.get("imu-axes")) o.imu_axes = *a;
    if (auto s = p.get("imu-sensor")) o.imu_sensor = *s;
    if (auto pl = p.get("imu-placement")) {
        if (*pl != "lower-back" && *pl != "sternum")
            throw UsageError("--imu-placement: expected lower-back or sternum, got '" + *pl + "'");
        o.imu_placement = *pl;
    }
    return o;
}

AnalysisOptions analysisOptionsFrom(const Parsed& p) {
    AnalysisOptions o;
    try {
        // The preset first, so that individual options refine it.
        if (auto pr = p.get("preset")) o.conventions.set("preset", *pr);
        for (const auto& n : Conventions::optionNames())
            if (n != "preset")
                if (auto v = p.get(n)) o.conventions.set(n, *v);
    } catch (const AnalysisError& e) {
        throw UsageError(e.what());
    }
    if (auto h = p.number("height-cm")) {
        if (!(*h >= 50 && *h <= 250)) throw UsageError("--height-cm: expected 50–250 cm");
        o.height_m = *h / 100.0;
    }
    if (auto m = p.number("mass-kg")) {
        if (!(*m >= 10 && *m <= 300)) throw UsageError("--mass-kg: expected 10–300 kg");
        o.mass_kg = *m;
    }
    if (auto h = p.number("imu-height-cm")) o.imu_height_m = *h / 100.0;
    if (auto e = p.get("com-estimators")) {
        if (*e != "all" && *e != "default")
            throw UsageError("--com-estimators: expected all or default, got '" + *e + "'");
        o.all_com_methods = *e == "all";
    }
    return o;
}

std::string fmtValue(const Measure& m) {
    if (!m.value) return "null (" + m.reason.english() + ")";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g %s", *m.value, m.unit.c_str());
    return buf;
}

int helpOrVersion(const std::vector<std::string>& args) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::fputs(kMainHelp, stdout);
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        std::printf("swaylab-cli %s\n", softwareVersion());
        return 0;
    }
    return -1;
}

int runReportingErrors(const std::function<int()>& command) {
    try {
        return command();
    } catch (const UsageError& e) {
        std::fprintf(stderr, "swaylab-cli: %s\n", printable(e.what()).c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swaylab-cli: %s\n", printable(e.what()).c_str());
        return 1;
    }
}

std::string printable(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return out;
}

std::string tableText(const std::string& input, const TrialResult& r, const std::string& featureNames) {
    std::string o = printable(input) + "\n";
    char buf[512];
    for (const auto& f : r.quality.flags) {
        std::snprintf(buf, sizeof buf, "  [%s] %s: ", toString(f.severity), f.id.c_str());
        o += buf + f.message() + "\n";
    }
    for (const auto& [id, m] : r.measures.items()) {
        if (id.rfind("com_", 0) == 0) continue;  // the other COM methods: see --json
        std::snprintf(buf, sizeof buf, "  %-40s ", id.c_str());
        o += buf + fmtValue(m) + "\n";
    }
    if (!featureNames.empty()) {
        o += "  " + featureNames + " names:\n";
        for (const NamedFeature& f : namedFeatures(featureNames, r.measures)) {
            if (f.value)
                std::snprintf(buf, sizeof buf, "  %-48s %.10g %s\n", f.name.c_str(), *f.value,
                              f.unit.c_str());
            else
                std::snprintf(buf, sizeof buf, "  %-48s null (%s)\n", f.name.c_str(),
                              f.reason.english().c_str());
            o += buf;
        }
    }
    return o;
}

const char* const kMainHelp = R"(swaylab-cli — SwayLab posturography, headless

Usage: swaylab-cli COMMAND [OPTIONS]   (swaylab-cli COMMAND --help for details)

Commands:
  simulate   simulate a quiet-stance trial and write a trial file (.h5)
  analyze    compute COP, COM and IMU sway measures of one or more recordings
  convert    convert a recording to a trial file (.h5) or CSV with derived series
  import     add recordings to a study as trials of a patient
  patients   add and list patients of a study
  trials     list the trials of a study
  record     record one trial headless (simulator, serial device or Wii Balance Board)
  devices    the study's device settings: load cells' distances, IMU height, per kind of device
  study      where the registry is; a study on a PostgreSQL server (init), or moved there (migrate)
  batch      re-analyse a study, rebuild its registry from the trial files, or export it (CSV, JSON, anonymised)
  demo       headless end-to-end demo: simulated subject, recorded trial, analysis, stored result
  report     the A4 PDF report of a visit (swaylab-cli report --help)
  measures   list every measure: id, SI unit, label, domain and the paper it comes from

Options:
  --help       this text
  --version    the software version
)";

}  // namespace swaylab::cli
