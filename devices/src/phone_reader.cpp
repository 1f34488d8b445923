// Smartphone IMU exports: phyphox (one CSV per sensor, or the zip phyphox writes) and Sensor Logger
// (a folder or a zip of per-sensor CSV files). Checked against phyphox's exporter
// (phyphox-android DataExport.java: quoted header cells, "0.000000000E0" numbers, comma, tab or
// semicolon separators, decimal point or comma, NaN padding, meta/ folder) and against a real
// Sensor Logger export of an iPhone 12 (../shared/data/phone: time in ns since the epoch,
// seconds_elapsed, then z,y,x; Accelerometer.csv without gravity), with Sensor Logger's documented
// units and frames (awesome-sensor-logger UNITS.md, COORDINATES.md, CROSSPLATFORM.md).
//
// Columns are identified by structure and unit, not by English names: a time column in seconds,
// then axis columns whose name holds a lone x, y or z and whose unit is an acceleration (m/s^2, g)
// or an angular rate (rad/s, deg/s). Whether an acceleration includes gravity is decided by its
// mean magnitude (about 9.8 m/s² or about 0), not by its name. Each sensor keeps its own, irregular
// time stamps; all are resampled by linear interpolation onto one uniform grid over the stretch
// every sensor covers, and the resampling is recorded in the recording's metadata.
#include <zip.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swaylab/devices/clock.h"
#include "swaylab/devices/imu_axes.h"
#include "swaylab/devices/reader.h"
#include "text_layouts.h"

namespace swaylab {
namespace {

constexpr double kG = 9.80665;  // Sensor Logger's and phyphox's standard gravity [m/s²]
constexpr std::size_t kMaxEntries = 4096;

struct CsvFile {
    std::string name;  // shown in messages: the folder's or zip's path and the entry
    std::string base;  // the entry's file name, lower case, without ".csv"
    std::string text;
};

enum class Kind { Acc, AccNoGravity, Gravity, Gyro };

struct SensorTable {
    std::string file;
    Kind kind = Kind::Acc;
    bool sensorLogger = false;
    std::vector<double> t;                 // [s] on the export's clock
    std::vector<std::array<double, 3>> v;  // sensor axes x, y, z, SI (m/s², rad/s)
    std::size_t skipped = 0;               // rows without values (phyphox pads with NaN)
    double maxGap = 0;                     // [s]
    std::optional<std::int64_t> epochNs;   // Sensor Logger: the first stamp [ns since the epoch]
};

std::vector<std::string_view> splitCells(std::string_view line, char sep) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    bool quoted = false;
    for (std::size_t i = 0; i <= line.size(); ++i) {
        if (i < line.size() && line[i] == '"') quoted = !quoted;
        if (i == line.size() || (line[i] == sep && !quoted)) {
            out.push_back(line.substr(start, i - start));
            start = i + 1;
        }
    }
    return out;
}

// The separator of a header line: a tab or a semicolon outside quotes wins over a comma (phyphox's
// "Tabulator" and "Semicolon" formats may use a decimal comma).
char separatorOf(std::string_view header) {
    bool quoted = false;
    std::size_t tabs = 0, semis = 0, commas = 0;
    for (char c : header) {
        if (c == '"') quoted = !quoted;
        if (quoted) continue;
        tabs += c == '\t';
        semis += c == ';';
        commas += c == ',';
    }
    return tabs ? '\t' : semis ? ';' : commas ? ',' : '\0';
}

// The axis a column name stands for: a lone x, y or z among its words ("Acceleration x",
// "Accel_X", "Beschleunigung x", "Gyroscope z"); -1 when there is none or more than one.
int axisOf(const std::string& name) {
    int axis = -1;
    std::string word;
    auto flush = [&] {
        if (word.size() == 1 && word[0] >= 'x' && word[0] <= 'z') axis = axis == -1 ? word[0] - 'x' : -2;
        word.clear();
    };
    for (char c : name + " ") {
        if (std::isalnum(static_cast<unsigned char>(c)))
            word.push_back(c);
        else
            flush();
    }
    return axis < 0 ? -1 : axis;
}

// A cell's number (text::parseNumber) after the decimal comma, if the file uses one; an empty cell
// is no number.
std::optional<double> number(std::string_view cell, bool decimalComma, std::string& scratch) {
    scratch = text::trim(cell);
    if (scratch.empty()) return std::nullopt;
    if (decimalComma) std::replace(scratch.begin(), scratch.end(), ',', '.');
    return text::parseNumber(scratch);
}

// Reads the sensors of one CSV file (none when it is no sensor table, such as phyphox's meta files).
std::vector<SensorTable> parseSensorCsv(const CsvFile& f) {
    std::string_view text = f.text;
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    const std::size_t eol = text.find('\n');
    const std::string_view header = text.substr(0, eol);
    if (header.size() > 4096) return {};
    const char sep = separatorOf(header);
    if (!sep) return {};
    std::vector<std::string> names;
    for (auto c : splitCells(header, sep)) names.push_back(text::trim(c));
    if (names.size() < 2 || names.size() > 64) return {};

    // Sensor Logger: time (ns since the epoch), seconds_elapsed, then z, y, x; the sensor is named by
    // the file (its units are fixed: m/s², rad/s).
    std::vector<SensorTable> out;
    int timeCol = -1;
    bool nanoseconds = false, sensorLogger = false;
    struct Group {
        Kind kind;
        double factor;
        std::array<int, 3> col{-1, -1, -1};
    };
    std::vector<Group> groups;
    auto has = [&](const char* n) {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (text::lower(names[i]) == n) return static_cast<int>(i);
        return -1;
    };
    if (has("seconds_elapsed") >= 0 && has("x") >= 0 && has("y") >= 0 && has("z") >= 0) {
        sensorLogger = true;
        timeCol = has("time");
        nanoseconds = timeCol >= 0;
        if (timeCol < 0) timeCol = has("seconds_elapsed");
        Kind k;
        const std::string& b = f.base;
        if (b == "accelerometer")
            k = Kind::AccNoGravity;
        else if (b == "totalacceleration")
            k = Kind::Acc;
        else if (b == "gravity")
            k = Kind::Gravity;
        else if (b == "gyroscope")
            k = Kind::Gyro;
        else
            return {};  // uncalibrated (g on iOS), magnetometer, orientation...: not used
        groups.push_back({k, 1.0, {has("x"), has("y"), has("z")}});
    } else {
        // phyphox and the like: the first column is a time in seconds, whatever its language.
        if (text::lower(text::parseHeader(names[0]).unit) != "s") return {};
        timeCol = 0;
        const bool linearHint = f.base.find("linear") != std::string::npos;
        const bool gravityHint = f.base.find("gravity") != std::string::npos;
        for (std::size_t i = 1; i < names.size(); ++i) {
            const text::Header h = text::parseHeader(names[i]);
            const std::string& n = h.name;
            // The unit decides: an acceleration or an angular rate (a column without one is not used).
            const auto acc = h.unit.empty() ? std::nullopt : text::unitFactor('A', h.unit);
            const auto rate = h.unit.empty() || acc ? std::nullopt : text::unitFactor('G', h.unit);
            const int axis = axisOf(n);
            if ((!acc && !rate) || axis < 0) continue;  // "Absolute acceleration (m/s^2)" and others
            const bool linear = linearHint || n.find("linear") != std::string::npos;
            const Kind k = rate                                                    ? Kind::Gyro
                           : gravityHint || n.find("gravity") != std::string::npos ? Kind::Gravity
                           : linear                                                ? Kind::AccNoGravity
                                                                                   : Kind::Acc;
            auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) {
                return x.kind == k && x.col[static_cast<std::size_t>(axis)] < 0;
            });
            if (g == groups.end()) {
                groups.push_back({k, acc ? *acc : *rate, {-1, -1, -1}});
                g = groups.end() - 1;
            }
            g->col[static_cast<std::size_t>(axis)] = static_cast<int>(i);
        }
        std::erase_if(groups, [](const Group& g) { return g.col[0] < 0 || g.col[1] < 0 || g.col[2] < 0; });
        if (groups.empty()) return {};
    }
    const bool decimalComma =
        sep != ',' &&
        text.substr(eol == std::string_view::npos ? text.size() : eol).substr(0, 4096).find(',') !=
            std::string_view::npos;
    for (const Group& g : groups) {
        SensorTable s;
        s.file = f.name;
        s.kind = g.kind;
        s.sensorLogger = sensorLogger;
        out.push_back(std::move(s));
    }
    std::optional<std::int64_t> t0ns;
    std::string scratch;
    std::size_t pos = eol == std::string_view::npos ? text.size() : eol + 1, line = 1;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view row = text.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        if (text::trim(row).empty()) continue;
        const auto cells = splitCells(row, sep);
        auto where = [&] { return "line " + std::to_string(line); };
        if (cells.size() < names.size())
            throw ReadError(f.name, where(),
                            "expected " + std::to_string(names.size()) + " cells as in the header, found " +
                                std::to_string(cells.size()));
        double t;
        if (nanoseconds) {
            const std::string c = text::trim(cells[static_cast<std::size_t>(timeCol)]);
            std::int64_t ns = 0;
            const auto [e, ec] = std::from_chars(c.data(), c.data() + c.size(), ns);
            if (ec != std::errc() || e != c.data() + c.size())
                throw ReadError(f.name, where() + ", column 'time'", "expected a time stamp in ns");
            if (!t0ns) t0ns = ns;
            // Seconds since this file's first stamp, exact in integers; the files are put on one
            // clock by their epochs (readPhoneExport).
            t = static_cast<double>(ns - *t0ns) * 1e-9;
        } else {
            const auto v = number(cells[static_cast<std::size_t>(timeCol)], decimalComma, scratch);
            if (!v) throw ReadError(f.name, where() + ", column '" + names[0] + "'", "expected a time in s");
            t = *v;
        }
        for (std::size_t gi = 0; gi < groups.size(); ++gi) {
            SensorTable& s = out[gi];
            std::array<double, 3> v{};
            bool ok = std::isfinite(t);
            for (std::size_t a = 0; a < 3; ++a) {
                const std::size_t c = static_cast<std::size_t>(groups[gi].col[a]);
                const auto x = number(cells[c], decimalComma, scratch);
                if (!x)
                    throw ReadError(f.name, where() + ", column '" + names[c] + "'",
                                    "expected a number, found '" + text::trim(cells[c].substr(0, 30)) + "'");
                v[a] = *x * groups[gi].factor;
                ok = ok && std::isfinite(v[a]);
            }
            if (!ok) {
                ++s.skipped;
                continue;
            }
            if (!s.t.empty()) {
                if (t == s.t.back()) continue;  // a duplicated row
                if (t < s.t.back())
                    throw ReadError(f.name, where(),
                                    "time stamps go back (" + std::to_string(t) + " s after " +
                                        std::to_string(s.t.back()) + " s)");
                s.maxGap = std::max(s.maxGap, t - s.t.back());
            }
            s.t.push_back(t);
            s.v.push_back(v);
        }
    }
    for (SensorTable& s : out) s.epochNs = t0ns;
    for (SensorTable& s : out)
        if (s.v.size() < 2)
            throw ReadError(f.name, "", "fewer than 2 samples with values: expected a sensor recording");
    return out;
}

// The CSV files of a folder, a zip archive or a single file, and phyphox's meta/time.csv (in the
// folder, the archive, or beside a single file) into `timeMeta`.
std::vector<CsvFile> gatherFiles(const std::string& path, const ReadOptions& opt,
                                 std::optional<CsvFile>& timeMeta) {
    namespace fs = std::filesystem;
    std::vector<CsvFile> files;
    std::size_t budget = opt.max_bytes;
    auto baseOf = [](std::string name) {
        const std::size_t slash = name.find_last_of('/');
        if (slash != std::string::npos) name = name.substr(slash + 1);
        name = text::lower(name);
        if (name.ends_with(".csv")) name.resize(name.size() - 4);
        return name;
    };
    std::error_code ec;
    const auto metaBeside = [&](const fs::path& dir) {
        const fs::path p = dir / "meta" / "time.csv";
        if (fs::is_regular_file(p, ec))
            timeMeta = CsvFile{p.string(), "time", readFileBytes(p.string(), 1 << 16)};
    };
    if (fs::is_directory(path, ec)) {
        metaBeside(path);
        std::vector<fs::path> entries;
        for (const auto& e : fs::directory_iterator(path, ec)) {
            if (entries.size() > kMaxEntries) throw ReadError(path, "", "more than 4096 files in the folder");
            if (e.is_regular_file(ec) && text::lower(e.path().extension().string()) == ".csv")
                entries.push_back(e.path());
        }
        if (ec) throw ReadError(path, "", "cannot list the folder (" + ec.message() + ")");
        std::sort(entries.begin(), entries.end());
        for (const auto& p : entries) {
            // Only the files whose header is a sensor table are read whole (a folder of other
            // recordings costs a 4-kB look at each).
            if (!looksPhoneExport(p.string(), readFileHead(p.string(), 4096))) continue;
            std::string bytes = readFileBytes(p.string(), budget);
            budget -= bytes.size();
            files.push_back({p.string(), baseOf(p.filename().string()), std::move(bytes)});
        }
        return files;
    }
    std::string bytes = readFileBytes(path, opt.max_bytes);
    if (!bytes.starts_with("PK\x03\x04")) {
        metaBeside(fs::path(path).parent_path());
        files.push_back({path, baseOf(path), std::move(bytes)});
        return files;
    }
    // A zip archive, read from memory (the size was checked, no second open of the path).
    zip_error_t zerr;
    zip_error_init(&zerr);
    zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &zerr);
    if (!src) throw ReadError(path, "", "cannot read the zip archive");
    zip_t* raw = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &zerr);
    if (!raw) {
        const std::string why = zip_error_strerror(&zerr);
        zip_source_free(src);
        zip_error_fini(&zerr);
        throw ReadError(path, "", "not a readable zip archive (" + why + ")");
    }
    zip_error_fini(&zerr);
    std::unique_ptr<zip_t, decltype(&zip_discard)> z(raw, zip_discard);
    const zip_int64_t n = zip_get_num_entries(z.get(), 0);
    if (n < 0 || static_cast<std::size_t>(n) > kMaxEntries)
        throw ReadError(path, "", "the zip archive lists more than 4096 entries");
    for (zip_int64_t i = 0; i < n; ++i) {
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat_index(z.get(), static_cast<zip_uint64_t>(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_NAME))
            continue;
        const std::string name = st.name;
        const std::string lname = text::lower(name);
        const bool isTimeMeta = lname == "meta/time.csv" || lname.ends_with("/meta/time.csv");
        if (!lname.ends_with(".csv") || (lname.find("meta/") != std::string::npos && !isTimeMeta) ||
            name.find("__MACOSX") == 0)
            continue;
        if (isTimeMeta && (st.valid & ZIP_STAT_SIZE) && st.size > (1 << 16))
            continue;  // no phyphox time file
        const std::string shown = path + ":" + name;
        if ((st.valid & ZIP_STAT_SIZE) && st.size > budget)
            throw ReadError(shown, "",
                            "declares " + std::to_string(st.size) + " bytes, more than the " +
                                std::to_string(budget) + " left to read");
        std::unique_ptr<zip_file_t, decltype(&zip_fclose)> zf(
            zip_fopen_index(z.get(), static_cast<zip_uint64_t>(i), 0), zip_fclose);
        if (!zf)
            throw ReadError(shown, "", std::string("cannot open the entry (") + zip_strerror(z.get()) + ")");
        std::string text;
        char buf[65536];
        for (;;) {
            const zip_int64_t got = zip_fread(zf.get(), buf, sizeof buf);
            if (got < 0)
                throw ReadError(shown, "byte " + std::to_string(text.size()),
                                std::string("damaged entry (") + zip_file_strerror(zf.get()) + ")");
            if (got == 0) break;
            if (text.size() + static_cast<std::size_t>(got) > budget)
                throw ReadError(shown, "",
                                "inflates past the " + std::to_string(budget) + " bytes left to read");
            text.append(buf, static_cast<std::size_t>(got));
        }
        budget -= text.size();
        if (isTimeMeta)
            timeMeta = CsvFile{shown, "time", std::move(text)};
        else
            files.push_back({shown, baseOf(name), std::move(text)});
    }
    return files;
}

double median(std::vector<double> d) {
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    return d[d.size() / 2];
}

// Linear interpolation of a table's axis `a` at uniform times t0 + i/fs.
void resampleInto(const SensorTable& s, double t0, double fs, std::size_t n,
                  std::vector<std::array<double, 3>>& out) {
    out.assign(n, {});
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = t0 + static_cast<double>(i) / fs;
        while (j + 2 < s.t.size() && s.t[j + 1] < t) ++j;
        const double span = s.t[j + 1] - s.t[j];
        const double w = span > 0 ? std::clamp((t - s.t[j]) / span, 0.0, 1.0) : 0.0;
        for (std::size_t a = 0; a < 3; ++a) out[i][a] = s.v[j][a] + w * (s.v[j + 1][a] - s.v[j][a]);
    }
}

double medianRate(const SensorTable& s) {
    std::vector<double> d;
    for (std::size_t i = 1; i < s.t.size(); ++i) d.push_back(s.t[i] - s.t[i - 1]);
    return 1.0 / median(std::move(d));
}

std::string describe(const SensorTable& s) {
    char buf[256];
    const double fs = medianRate(s);
    std::snprintf(buf, sizeof buf, "%s: %zu samples, median %.2f Hz, largest gap %.3f s%s", s.file.c_str(),
                  s.v.size(), fs, s.maxGap,
                  s.skipped ? (", " + std::to_string(s.skipped) + " rows without values").c_str() : "");
    return buf;
}

}  // namespace

bool looksPhoneExport(const std::string& path, const std::string& head) {
    if (head.starts_with("PK\x03\x04")) return true;
    CsvFile f{path, "", head.substr(0, head.find('\n'))};
    const std::size_t slash = path.find_last_of('/');
    f.base = text::lower(path.substr(slash == std::string::npos ? 0 : slash + 1));
    if (f.base.ends_with(".csv")) f.base.resize(f.base.size() - 4);
    // Only the header decides (the rows are read later): a phone sensor table's header.
    f.text += "\n";
    try {
        return !parseSensorCsv(f).empty();
    } catch (const ReadError&) {
        return true;  // a sensor header without rows: the phone reader says so
    }
}

// phyphox's meta/time.csv: "event","experiment time","system time"[,"system time text"], one row
// per START and PAUSE (real exports of phyphox 1.1.x: comma or tab separated, the system time in
// Unix seconds). The Unix time of experiment time 0, from the one START; none when the
// measurement was paused and restarted (experiment time then stops during pauses: no one offset)
// or the file is not that table.
std::optional<double> phyphoxClockZero(const CsvFile& f) {
    std::string_view all = f.text;
    std::vector<std::string_view> lines;
    for (std::size_t s = 0; s < all.size();) {
        std::size_t e = all.find('\n', s);
        if (e == std::string_view::npos) e = all.size();
        std::string_view l = all.substr(s, e - s);
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        if (!l.empty()) lines.push_back(l);
        s = e + 1;
    }
    if (lines.size() < 2) return std::nullopt;
    const char sep = separatorOf(lines[0]);
    if (!sep) return std::nullopt;
    auto unquote = [](std::string_view c) {
        std::string s = text::lower(text::trim(c));
        if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
        return s;
    };
    const auto head = splitCells(lines[0], sep);
    int ev = -1, exp = -1, sys = -1;
    for (std::size_t c = 0; c < head.size(); ++c) {
        const std::string h = unquote(head[c]);
        if (h == "event") ev = static_cast<int>(c);
        if (h == "experiment time") exp = static_cast<int>(c);
        if (h == "system time") sys = static_cast<int>(c);
    }
    if (ev < 0 || exp < 0 || sys < 0) return std::nullopt;
    std::optional<double> zero;
    int starts = 0;
    std::string scratch;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto cells = splitCells(lines[i], sep);
        if (cells.size() < head.size() || unquote(cells[static_cast<std::size_t>(ev)]) != "start") continue;
        ++starts;
        // A decimal comma only with a separator that is not one ("Semicolon, decimal comma").
        const bool comma = sep != ',';
        const auto e = number(cells[static_cast<std::size_t>(exp)], comma, scratch);
        const auto s = number(cells[static_cast<std::size_t>(sys)], comma, scratch);
        if (e && s && std::isfinite(*e) && looksUnixTime(*s)) zero = *s - *e;
    }
    return starts == 1 ? zero : std::nullopt;
}

Recording readPhoneExport(const std::string& path, const ReadOptions& opt) {
    std::optional<CsvFile> timeMeta;
    const std::vector<CsvFile> files = gatherFiles(path, opt, timeMeta);
    std::vector<SensorTable> tables;
    for (const CsvFile& f : files)
        for (SensorTable& s : parseSensorCsv(f)) tables.push_back(std::move(s));
    std::error_code ec;
    if (tables.empty())
        throw ReadError(
            path, "",
            std::string(std::filesystem::is_directory(path, ec) ? "is a folder with no phone sensor table: "
                                                                : "no phone sensor table found: ") +
                "expected phyphox CSV files (a time column in s, then x, "
                "y, z in m/s^2 or rad/s) or a Sensor Logger export (time, seconds_elapsed, z, y, x)");
    // Sensor Logger's files each start at their own first stamp: put them on the shared epoch clock.
    std::optional<std::int64_t> epoch0;
    for (const SensorTable& s : tables)
        if (s.epochNs) epoch0 = epoch0 ? std::min(*epoch0, *s.epochNs) : *s.epochNs;
    for (SensorTable& s : tables)
        if (s.epochNs) {
            const double off = static_cast<double>(*s.epochNs - *epoch0) * 1e-9;
            for (double& t : s.t) t += off;
        }
    auto find = [&](Kind k) -> const SensorTable* {
        for (const SensorTable& s : tables)
            if (s.kind == k) return &s;
        return nullptr;
    };
    const SensorTable* acc = find(Kind::Acc);
    const SensorTable* free = find(Kind::AccNoGravity);
    const SensorTable* grav = find(Kind::Gravity);
    const SensorTable* gyro = find(Kind::Gyro);
    const bool sensorLogger = tables.front().sensorLogger;
    auto meanMagnitude = [](const SensorTable& s) {
        double x = 0, y = 0, z = 0;
        for (const auto& v : s.v) x += v[0], y += v[1], z += v[2];
        const double n = static_cast<double>(s.v.size());
        return std::sqrt(x * x + y * y + z * z) / n;
    };
    // An acceleration "with g" that is gravity-free after all (or the reverse) is taken for what it is.
    if (acc && meanMagnitude(*acc) < 0.3 * kG) std::swap(acc, free);
    if (!acc && free && meanMagnitude(*free) > 0.7 * kG) std::swap(acc, free);
    if (!acc && !(free && grav)) {
        if (free)
            throw ReadError(free->file, "",
                            "acceleration without gravity (mean " +
                                std::to_string(meanMagnitude(*free)).substr(0, 5) +
                                " m/s^2): the trunk's tilt and sway angle need gravity; export "
                                "TotalAcceleration.csv or Gravity.csv with it (Sensor Logger), or phyphox's "
                                "\"Acceleration with g\"");
        throw ReadError(path, "",
                        "no accelerometer table: expected the phone's acceleration (x, y, z in m/s^2)");
    }
    // The grid: uniform at the accelerometer's median rate (whole hertz above 20 Hz), over the
    // stretch every sensor used covers.
    const SensorTable& base = acc ? *acc : *free;
    std::vector<const SensorTable*> used = {&base};
    if (!acc) used.push_back(grav);
    if (gyro) used.push_back(gyro);
    double t0 = -INFINITY, t1 = INFINITY;
    for (const SensorTable* s : used) t0 = std::max(t0, s->t.front()), t1 = std::min(t1, s->t.back());
    double fs = medianRate(base);
    if (fs > 20) fs = std::round(fs);
    if (!(t1 > t0) || !std::isfinite(fs) || fs <= 0)
        throw ReadError(path, "", "the sensors' time stamps do not overlap: expected one recording");
    const double span = (t1 - t0) * fs;
    if (!(span < 4.0 * static_cast<double>(base.v.size()) + 16))
        throw ReadError(base.file, "",
                        "time stamps span " + std::to_string(t1 - t0) + " s for " +
                            std::to_string(base.v.size()) + " samples: a stamp is wrong");
    const std::size_t n = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
    std::vector<std::array<double, 3>> a, g, w;
    resampleInto(base, t0, fs, n, a);
    std::string gravityNote = acc ? "acceleration with gravity (" + acc->file + ")" : "";
    if (!acc) {
        resampleInto(*grav, t0, fs, n, g);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = 0; k < 3; ++k) a[i][k] += g[i][k];
        gravityNote = "acceleration without gravity plus gravity (" + free->file + " + " + grav->file + ")";
    }
    if (gyro) resampleInto(*gyro, t0, fs, n, w);
    const std::string spec = opt.imu_axes.empty() ? phoneAxesFor(path, opt.imu_placement) : opt.imu_axes;
    const ImuAxisMap map = parseImuAxes(path, spec);
    ImuData m;
    m.fs = fs;
    for (std::size_t i = 0; i < n; ++i) {
        appendMapped(m, map, a[i].data(), gyro ? w[i].data() : nullptr);
        m.time.push_back(static_cast<double>(i) / fs);
    }
    // The vertical axis must carry gravity. Sensor Logger on iOS (without "Standardise Units &
    // Frames") reports accelerations as inertial force, the negative of Android's: flipped here.
    double v = 0;
    for (double x : m.acc_v) v += x;
    v /= static_cast<double>(n);
    std::string signNote;
    if (v < -0.5 * kG && sensorLogger) {
        for (Series* s : {&m.acc_ap, &m.acc_ml, &m.acc_v})
            for (double& x : *s) x = -x;
        signNote = "; accelerations negated (iOS inertial-force convention)";
        v = -v;
    }
    if (v < 0.5 * kG)
        throw ReadError(path, "--imu-placement",
                        "the phone's vertical axis reads " + std::to_string(v).substr(0, 5) +
                            " m/s^2 of gravity's 9.81: it was not worn top edge up as axes " + spec +
                            " say; give --imu-placement or --imu-axes");
    Recording r;
    r.imu = std::move(m);
    r.metadata["source.format"] = sensorLogger ? "phone export (Sensor Logger)" : "phone export (phyphox)";
    r.metadata["source.file"] = path;
    r.metadata["imu.axes"] = spec;
    r.metadata["imu.placement"] = opt.imu_axes.empty()
                                      ? (opt.imu_placement.empty() ? "lower-back" : opt.imu_placement)
                                      : "custom (--imu-axes)";
    std::string timing;
    for (const SensorTable* s : used) timing += (timing.empty() ? "" : "; ") + describe(*s);
    char buf[200];
    std::snprintf(
        buf, sizeof buf,
        "; resampled to %.6g Hz by linear interpolation on each sensor's stamps, from %.4f s to %.4f s", fs,
        t0, t1);
    r.metadata["imu.timing"] = timing + buf;
    r.metadata["imu.gravity"] = gravityNote + signNote;
    // The grid's zero in Unix time, for aligning with a plate recorded apart (clock.h): Sensor
    // Logger's stamps are ns since the epoch; phyphox's experiment time is placed by meta/time.csv.
    if (epoch0)
        setClockEpoch(r, static_cast<double>(*epoch0 / 1000) * 1e-6 + t0);
    else if (const auto z = timeMeta ? phyphoxClockZero(*timeMeta) : std::nullopt)
        setClockEpoch(r, *z + t0);
    return r;
}

}  // namespace swaylab
