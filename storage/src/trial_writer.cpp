// The trial-file writer (schema: docs/trial-file.md): the file is built in memory with HDF5's core
// driver and written atomically.
#include "swaylab/storage/trial_file.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <optional>

#include "hdf5_common.h"
#include "swaylab/core/dsp.h"
#include "swaylab/core/version.h"
#include "swaylab/devices/reader.h"
#include "swaylab/storage/results_text.h"

namespace swaylab {
namespace {

// The smallest k in 0..9 such that every value is bit-for-bit c / 10^k with an integer |c| < 2^31,
// else nothing (NaN, infinities, -0.0 and values of finer resolution all give nothing).
std::optional<int> decimalScale(const Series& v) {
    if (v.empty()) return std::nullopt;
    for (int k = 0; k <= 9; ++k) {
        const double scale = h5::kPow10[k];
        bool ok = true;
        for (const double x : v) {
            const double c = std::nearbyint(x * scale) + 0.0;  // an integer has no -0
            if (!(std::abs(c) < 2147483647.0) ||
                std::bit_cast<std::uint64_t>(c / scale) != std::bit_cast<std::uint64_t>(x)) {
                ok = false;
                break;
            }
        }
        if (ok) return k;
    }
    return std::nullopt;
}

class Writer {
  public:
    // The file is built in memory (HDF5 core driver, no backing store) so that HDF5 never writes to
    // disk: a full disk or an I/O error then happens in our own atomic writer, which reports it and
    // leaves nothing behind (HDF5 crashes at exit after a failed flush of a file on disk).
    explicit Writer(const std::string& path) : path_(path) {
        h5::Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        H5Pset_fapl_core(fapl, 1 << 20, 0);
        file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
        if (file_ < 0) throw StorageError(path + ": cannot create the HDF5 file");
    }
    ~Writer() {
        if (file_ >= 0) H5Fclose(file_);
    }
    /// The complete file image, sealed (with the second seal when every string is fixed-length);
    /// closes the in-memory file.
    std::string image(bool fixedStrings = true) {
        if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw StorageError(path_ + ": HDF5 flush failed");
        const ssize_t n = H5Fget_file_image(file_, nullptr, 0);
        if (n <= 0) throw StorageError(path_ + ": cannot take the HDF5 file image");
        std::string bytes;
        bytes.reserve(static_cast<std::size_t>(n) + 128);  // room for the seal
        bytes.resize(static_cast<std::size_t>(n));
        if (H5Fget_file_image(file_, bytes.data(), bytes.size()) != n)
            throw StorageError(path_ + ": cannot take the HDF5 file image");
        H5Fclose(file_);
        file_ = -1;
        h5::seal(bytes, fixedStrings);  // the SHA-256 of the image after it (hdf5_common.h)
        return bytes;
    }
    hid_t root() const { return file_; }
    static constexpr hsize_t kChunk = 16384;  // samples per chunk

    hid_t group(const std::string& name) {
        hid_t g = H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (g < 0) throw StorageError(path_ + ": cannot create group " + name);
        H5Gclose(g);
        return 0;
    }
    /// A float64 series. When every value is exactly c / 10^k for integers |c| < 2^31 and one k in
    /// 0..9 (what a device's decimal or ADC resolution gives), it is stored as int32 c with the
    /// attribute decimal_scale = k: lossless (checked bit for bit here) and 3–5× smaller after
    /// shuffle + deflate than float64 noise bits. Anything else is stored as float64.
    void series(const std::string& name, const Series& v, const std::string& unit, int level = 1) {
        const hsize_t n = v.size();
        const std::optional<int> k = decimalScale(v);
        h5::Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
        h5::Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        if (n > 0) {
            const hsize_t chunk = std::min<hsize_t>(n, kChunk);
            H5Pset_chunk(dcpl, 1, &chunk);
            H5Pset_shuffle(dcpl);
            H5Pset_deflate(dcpl, static_cast<unsigned>(level));
        }
        h5::Handle ds(H5Dcreate2(file_, name.c_str(), k ? H5T_STD_I32LE : H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                 dcpl, H5P_DEFAULT),
                      H5Dclose);
        if (ds < 0) throw StorageError(path_ + ": cannot create dataset " + name);
        if (n > 0) {
            herr_t written;
            if (k) {
                const double scale = h5::kPow10[*k];
                std::vector<std::int32_t> c(v.size());
                for (std::size_t i = 0; i < v.size(); ++i)
                    c[i] = static_cast<std::int32_t>(std::nearbyint(v[i] * scale));
                written = H5Dwrite(ds, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.data());
            } else {
                written = H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
            }
            if (written < 0) throw StorageError(path_ + ": writing " + name + " failed");
        }
        if (k) {
            attr(name, "decimal_scale", static_cast<double>(*k));
            attr(name, "encoding", "value = stored integer / 10^decimal_scale (exact)");
        }
        if (!unit.empty()) attr(name, "unit", unit);
    }
    // Strings are fixed-length (UTF-8, padded with NULs to the longest): nothing goes to HDF5's
    // global heap (the second seal says so; hdf5_common.h).
    static hid_t fixedString(std::size_t size) {  // a new type id: the caller closes it
        const hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, std::max<std::size_t>(1, size));
        H5Tset_strpad(type, H5T_STR_NULLPAD);
        H5Tset_cset(type, H5T_CSET_UTF8);
        return type;
    }
    void strings(const std::string& name, const std::vector<std::string>& v) {
        const hsize_t n = v.size();
        std::size_t size = 1;
        for (const auto& s : v) size = std::max(size, s.size());
        h5::Handle type(fixedString(size), H5Tclose);
        h5::Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
        h5::Handle ds(H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Dclose);
        if (ds < 0) throw StorageError(path_ + ": cannot create dataset " + name);
        std::string buf(static_cast<std::size_t>(n) * size, '\0');
        for (std::size_t i = 0; i < v.size(); ++i)
            std::copy(v[i].begin(), v[i].end(), buf.begin() + i * size);
        if (n > 0 && H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
            throw StorageError(path_ + ": writing " + name + " failed");
    }
    void attr(const std::string& obj, const std::string& key, const std::string& value) {
        h5::Handle type(fixedString(value.size()), H5Tclose);
        h5::Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        h5::Handle a(H5Acreate_by_name(file_, obj.c_str(), key.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT,
                                       H5P_DEFAULT),
                     H5Aclose);
        if (a < 0) throw StorageError(path_ + ": cannot write attribute " + obj + "@" + key);
        std::string padded = value;
        if (padded.empty()) padded.push_back('\0');
        H5Awrite(a, type, padded.data());
    }
    void attr(const std::string& obj, const std::string& key, double value) {
        h5::Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        h5::Handle a(H5Acreate_by_name(file_, obj.c_str(), key.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose);
        if (a < 0) throw StorageError(path_ + ": cannot write attribute " + obj + "@" + key);
        H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
    }

  private:
    std::string path_;
    hid_t file_ = -1;
};

std::string nowUtc() {
    std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

}  // namespace

namespace {
void writeHeader(Writer& w, const Recording& rec, const TrialInfo& info) {
    const std::string r = "/";
    w.attr(r, "schema", "swaylab-trial");
    w.attr(r, "schema_version", static_cast<double>(kTrialSchemaVersion));
    w.attr(r, "software_version", softwareVersion());
    w.attr(r, "written_utc", nowUtc());
    w.attr(r, "uuid", info.uuid);
    w.attr(r, "patient_id", info.patient_id);
    w.attr(r, "protocol", info.protocol);
    w.attr(r, "condition", info.condition.empty() ? rec.condition : info.condition);
    w.attr(r, "repetition", static_cast<double>(info.repetition));
    w.attr(r, "status", info.status);
    w.attr(r, "device", info.device);
    w.attr(r, "recorded_utc", info.recorded_utc.empty() ? nowUtc() : info.recorded_utc);
    w.attr(r, "examiner", info.examiner);
    w.attr(r, "notes", info.notes);
    w.attr(r, "axes",
           "ap = antero-posterior (anterior +), ml = medio-lateral (right +), v = vertical (up +); SI "
           "units");
}

// /subject, /metadata, /raw and /truth: everything that comes from the recording.
void writeRecording(Writer& w, const Recording& rec) {
    // Subject snapshot at the time of the trial.
    w.group("/subject");
    if (rec.subject.height_m) w.attr("/subject", "height_m", *rec.subject.height_m);
    if (rec.subject.mass_kg) w.attr("/subject", "mass_kg", *rec.subject.mass_kg);
    if (rec.subject.age_years) w.attr("/subject", "age_years", *rec.subject.age_years);
    w.attr("/subject", "sex", rec.subject.sex);
    w.group("/metadata");
    for (const auto& [k, v] : rec.metadata) w.attr("/metadata", k, v);
    w.group("/raw");
    w.attr("/raw", "plate_rate_hz", rec.fs);
    if (!rec.time.empty()) w.series("/raw/time", rec.time, "s");
    for (std::size_t p = 0; p < rec.plates.size(); ++p) {
        const std::string g = "/raw/plate" + std::to_string(p);
        w.group(g);
        w.attr(g, "frame",
               "x = ap, y = ml (right), z = down; force applied by the subject; moments about the "
               "transducer origin");
        const PlateGeometry geo = p < rec.geometry.size() ? rec.geometry[p] : PlateGeometry{};
        w.attr(g, "surface_from_origin_ap_m", geo.surface_from_origin_ap);
        w.attr(g, "surface_from_origin_ml_m", geo.surface_from_origin_ml);
        w.attr(g, "surface_from_origin_down_m", geo.surface_from_origin_down);
        w.attr(g, "length_ap_m", geo.length_ap);
        w.attr(g, "width_ml_m", geo.width_ml);
        w.attr(g, "centre_ap_m", geo.centre_ap);
        w.attr(g, "centre_ml_m", geo.centre_ml);
        const auto& s = rec.plates[p];
        w.series(g + "/fx", s.fx, "N");
        w.series(g + "/fy", s.fy, "N");
        w.series(g + "/fz", s.fz, "N");
        w.series(g + "/mx", s.mx, "N.m");
        w.series(g + "/my", s.my, "N.m");
        w.series(g + "/mz", s.mz, "N.m");
    }
    if (!rec.cop_ap.empty()) {
        w.series("/raw/cop_ap", rec.cop_ap, "m");
        w.series("/raw/cop_ml", rec.cop_ml, "m");
    }
    if (rec.load_cells) {
        const auto& lc = *rec.load_cells;
        w.group("/raw/load_cells");
        w.attr("/raw/load_cells", "width_ml_m", lc.width_ml);
        w.attr("/raw/load_cells", "length_ap_m", lc.length_ap);
        w.series("/raw/load_cells/tl", lc.tl, "N");
        w.series("/raw/load_cells/tr", lc.tr, "N");
        w.series("/raw/load_cells/bl", lc.bl, "N");
        w.series("/raw/load_cells/br", lc.br, "N");
    }
    if (rec.imu) {
        const auto& m = *rec.imu;
        w.group("/raw/imu");
        w.attr("/raw/imu", "rate_hz", m.fs);
        w.attr("/raw/imu", "frame",
               "sensor axes as mounted; acc = specific force; gyro_ap/ml = rates of the ap/ml sway angles");
        if (!m.time.empty()) w.series("/raw/imu/time", m.time, "s");
        w.series("/raw/imu/acc_ap", m.acc_ap, "m/s^2");
        w.series("/raw/imu/acc_ml", m.acc_ml, "m/s^2");
        w.series("/raw/imu/acc_v", m.acc_v, "m/s^2");
        if (m.hasGyro()) {
            w.series("/raw/imu/gyro_ap", m.gyro_ap, "rad/s");
            w.series("/raw/imu/gyro_ml", m.gyro_ml, "rad/s");
            w.series("/raw/imu/gyro_v", m.gyro_v, "rad/s");
        }
    }
    if (!rec.extra.empty()) {
        w.group("/raw/extra");
        for (std::size_t i = 0; i < rec.extra.size(); ++i) {
            const std::string d = "/raw/extra/" + std::to_string(i);
            w.series(d, rec.extra[i].values, rec.extra[i].unit);
            w.attr(d, "name", rec.extra[i].name);
        }
    }
    if (!rec.truth_com_ap.empty()) {
        w.group("/truth");
        w.series("/truth/com_ap", rec.truth_com_ap, "m");
        w.series("/truth/com_ml", rec.truth_com_ml, "m");
        w.series("/truth/cop_ap", rec.truth_cop_ap, "m");
        w.series("/truth/cop_ml", rec.truth_cop_ml, "m");
        if (!rec.truth_theta_ap.empty()) {
            w.series("/truth/theta_ap", rec.truth_theta_ap, "rad");
            w.series("/truth/theta_ml", rec.truth_theta_ml, "rad");
        }
    }
}

// Derived series are stored at 0.1 µm / 1e-7 rad (far below any plate's or IMU's accuracy): the
// integer form then applies, which makes them ~3× smaller and much faster to compress than float64.
Series atResolution(const Series& v) {
    Series out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        out[i] = std::abs(v[i]) < 200.0 ? dsp::roundToDecimals(v[i], 7) : v[i];  // int32 range
    return out;
}

// /results and /derived.
void writeResults(Writer& w, const TrialResult& res) {
    const TrialResult* result = &res;
    w.group("/results");
    w.attr("/results", "software_version", softwareVersion());
    w.attr("/results", "analysis_rate_hz", result->fs);
    w.group("/results/conventions");
    for (const auto& [k, v] : result->conventions.describe()) w.attr("/results/conventions", k, v);
    std::vector<std::string> ids, units, reasons, reasonTexts;
    Series values;
    for (const auto& [id, m] : result->measures.items()) {
        ids.push_back(id);
        units.push_back(m.unit);
        reasons.push_back(m.reason.english());
        reasonTexts.push_back(m.value ? std::string() : textJson(m.reason));
        values.push_back(m.value.value_or(std::nan("")));
    }
    w.strings("/results/measure_id", ids);
    w.strings("/results/measure_unit", units);
    w.strings("/results/measure_reason", reasons);  // English, for any HDF5 viewer
    w.strings("/results/measure_reason_text", reasonTexts);
    w.series("/results/measure_value", values, "");
    std::vector<std::string> q, qt;
    for (const auto& f : result->quality.flags) {
        q.push_back(f.id + "|" + toString(f.severity) + "|" + std::to_string(f.count) + "|" +
                    num(f.first_time) + "|" + f.message());
        qt.push_back(textJson(f.text));
    }
    w.strings("/results/quality", q);
    w.strings("/results/quality_text", qt);
    // Where each flag's samples are, one string per flag: "start end" pairs [s] joined by ';'.
    std::vector<std::string> spans;
    for (const auto& f : result->quality.flags) {
        std::string sp;
        for (const TimeSpan& t : f.spans)
            sp.append(sp.empty() ? "" : ";").append(num(t.start_s)).append(" ").append(num(t.end_s));
        spans.push_back(std::move(sp));
    }
    w.strings("/results/quality_spans", spans);
    w.group("/derived");
    w.series("/derived/cop_ap", atResolution(result->cop.ap), "m", 1);
    w.series("/derived/cop_ml", atResolution(result->cop.ml), "m", 1);
    for (const auto& c : result->com) {
        w.series("/derived/com_" + c.method + "_ap", atResolution(c.ap), "m", 1);
        w.series("/derived/com_" + c.method + "_ml", atResolution(c.ml), "m", 1);
    }
    if (result->imu) {
        w.series("/derived/imu_angle_ap", atResolution(result->imu->theta_ap), "rad", 1);
        w.series("/derived/imu_angle_ml", atResolution(result->imu->theta_ml), "rad", 1);
        // Where the angle's first sample lies from the plate's first: an IMU placed by its stamps.
        for (const char* d : {"/derived/imu_angle_ap", "/derived/imu_angle_ml"})
            w.attr(d, "start_s", result->imu->start_s);
    }
}

}  // namespace

void writeTrialFile(const std::string& path, const Recording& rec, const TrialInfo& info,
                    const TrialResult* result) {
    std::unique_lock<std::recursive_mutex> lock(h5::lock());
    h5::quiet();
    std::string bytes;
    {
        Writer w(path);
        writeHeader(w, rec, info);
        writeRecording(w, rec);
        if (result) writeResults(w, *result);
        bytes = w.image();
    }
    lock.unlock();  // the disk write needs no HDF5
    writeFileAtomically(path, bytes);
}

void rewriteTrialResults(const std::string& path, const Recording& rec, const TrialInfo& info,
                         const TrialResult& result) {
    std::unique_lock<std::recursive_mutex> lock(h5::lock());
    h5::quiet();
    std::string bytes;
    {
        // The file as it is now (checked: it was read just before, but may have changed since).
        const h5::SafeFile safe(
            path, kMaxTrialFileBytes, [&](hid_t) { (void)readTrialFile(path, false, TrialSource::OwnStudy); },
            false);  // a trial of the study, as re-analysis reads it
        const hid_t src = safe.id();
        Writer w(path);
        writeHeader(w, rec, info);
        // The recording's groups are copied as stored: their compressed chunks are not decoded and
        // compressed again (H5Ocopy copies raw chunks of plain numeric datasets as they are).
        for (const char* g : {"/subject", "/metadata", "/raw", "/truth"}) {
            if (H5Lexists(src, g, H5P_DEFAULT) <= 0) continue;
            if (H5Ocopy(src, g, w.root(), g, H5P_DEFAULT, H5P_DEFAULT) < 0)
                throw StorageError(path + ": cannot copy " + g + " into the rewritten file");
        }
        writeResults(w, result);
        // The copied groups keep their strings as stored: an older file's variable-length strings
        // keep the first seal (and its check in a child process when read).
        bytes = w.image(safe.fixedStrings());
    }
    lock.unlock();
    writeFileAtomically(path, bytes);
}

}  // namespace swaylab
