#include "swaylab/storage/trial_file.h"

#include <hdf5.h>

#include <Eigen/Dense>

#include <zlib.h>
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "swaylab/core/cpu_features.h"
#include "swaylab/core/dsp.h"
#include "swaylab/core/version.h"
#include "swaylab/devices/reader.h"

namespace swaylab {
namespace {

// Debian's HDF5 is the serial (not thread-safe) build: every HDF5 call of SwayLab runs under this
// lock, so a worker thread writing a trial and the GUI reading one never overlap. The writer's chunk
// compression (zlib only) runs outside HDF5 and in parallel.
std::recursive_mutex& hdf5Lock() {
    static std::recursive_mutex m;
    return m;
}

// HDF5 error printing is turned off once; errors are reported through exceptions with context.
void quietHdf5() {
    static std::once_flag once;
    std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

struct Handle {
    hid_t id = -1;
    herr_t (*close)(hid_t) = nullptr;
    Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (id >= 0 && close) close(id);
    }
    operator hid_t() const { return id; }
};

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

// The smallest k in 0..9 such that every value is bit-for-bit c / 10^k with an integer |c| < 2^31,
// else nothing (NaN, infinities, -0.0 and values of finer resolution all give nothing).
std::optional<int> decimalScale(const Series& v) {
    if (v.empty()) return std::nullopt;
    for (int k = 0; k <= 9; ++k) {
        const double scale = kPow10[k];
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
        Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        H5Pset_fapl_core(fapl, 1 << 20, 0);
        file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
        if (file_ < 0) throw StorageError(path + ": cannot create the HDF5 file");
    }
    ~Writer() {
        if (file_ >= 0) H5Fclose(file_);
    }
    /// The complete file image; closes the in-memory file.
    /// `hdf5` (held by the caller) is released while the chunks are compressed, which touches no
    /// HDF5 state, so that other threads' HDF5 work proceeds meanwhile.
    std::string image(std::unique_lock<std::recursive_mutex>& hdf5) {
        writeQueuedChunks(hdf5);
        if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw StorageError(path_ + ": HDF5 flush failed");
        const ssize_t n = H5Fget_file_image(file_, nullptr, 0);
        if (n <= 0) throw StorageError(path_ + ": cannot take the HDF5 file image");
        std::string bytes(static_cast<std::size_t>(n), '\0');
        if (H5Fget_file_image(file_, bytes.data(), bytes.size()) != n)
            throw StorageError(path_ + ": cannot take the HDF5 file image");
        H5Fclose(file_);
        file_ = -1;
        return bytes;
    }
    hid_t root() const { return file_; }
    static constexpr hsize_t kChunk = 16384;  // samples per chunk

    struct Queued {
        std::string name;
        std::vector<unsigned char> bytes;  // little-endian elements
        std::size_t elem;                  // bytes per element (8: float64, 4: int32)
        std::size_t count;                 // elements
        std::size_t chunk;                 // elements per chunk of this dataset
        int level;                         // deflate level
    };
    struct ChunkJob {
        const Queued* q;
        std::size_t index;  // chunk number
        std::vector<unsigned char> out;
        int status = Z_OK;
    };

    void writeQueuedChunks(std::unique_lock<std::recursive_mutex>& hdf5) {
        std::vector<ChunkJob> jobs;
        for (const auto& q : queued_)
            for (std::size_t c = 0; c * q.chunk < q.count; ++c) jobs.push_back({&q, c, {}, Z_OK});
        // Shuffle (byte planes of the elements) + deflate level 4, as H5Z shuffle + deflate.
        auto work = [&jobs](std::size_t from, std::size_t step) {
            std::vector<unsigned char> plane, full;
            for (std::size_t j = from; j < jobs.size(); j += step) {
                ChunkJob& job = jobs[j];
                const std::size_t n = job.q->chunk, e = job.q->elem, begin = job.index * n;
                const std::size_t have = std::min(n, job.q->count - begin);
                // A partial last chunk is stored full size (zeros past the end), as HDF5 does.
                full.assign(n * e, 0);
                std::memcpy(full.data(), job.q->bytes.data() + begin * e, have * e);
                plane.resize(n * e);
                for (std::size_t b = 0; b < e; ++b)
                    for (std::size_t i = 0; i < n; ++i) plane[b * n + i] = full[i * e + b];
                uLongf len = compressBound(static_cast<uLong>(plane.size()));
                job.out.resize(len);
                job.status = compress2(job.out.data(), &len, plane.data(), static_cast<uLong>(plane.size()),
                                       job.q->level);
                job.out.resize(len);
            }
        };
        const std::size_t threads =
            std::max<std::size_t>(1, std::min<std::size_t>({jobs.size(), cpu::usableCpuCount(), 4}));
        hdf5.unlock();
        std::vector<std::thread> pool;
        for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
        work(0, threads);
        for (auto& t : pool) t.join();
        hdf5.lock();
        for (const auto& job : jobs) {
            if (job.status != Z_OK) throw StorageError(path_ + ": compressing " + job.q->name + " failed");
            Handle ds(H5Dopen2(file_, job.q->name.c_str(), H5P_DEFAULT), H5Dclose);
            const hsize_t offset = static_cast<hsize_t>(job.index * job.q->chunk);
            if (ds < 0 || H5Dwrite_chunk(ds, H5P_DEFAULT, 0, &offset, job.out.size(), job.out.data()) < 0)
                throw StorageError(path_ + ": writing " + job.q->name + " failed (disk full?)");
        }
        queued_.clear();
    }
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
    void series(const std::string& name, const Series& v, const std::string& unit, int level = 4) {
        const hsize_t n = v.size();
        const std::optional<int> k = decimalScale(v);
        Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
        Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        if (n > 0) {
            const hsize_t chunk = std::min<hsize_t>(n, kChunk);
            H5Pset_chunk(dcpl, 1, &chunk);
            H5Pset_shuffle(dcpl);
            H5Pset_deflate(dcpl, static_cast<unsigned>(level));
        }
        Handle ds(H5Dcreate2(file_, name.c_str(), k ? H5T_STD_I32LE : H5T_IEEE_F64LE, space, H5P_DEFAULT,
                             dcpl, H5P_DEFAULT),
                  H5Dclose);
        if (ds < 0) throw StorageError(path_ + ": cannot create dataset " + name);
        // The chunks are shuffled and deflated by us, in parallel, and written with H5Dwrite_chunk
        // when the image is taken: the same bytes HDF5's shuffle + deflate filters would produce,
        // so any HDF5 reader reads the file, at a fraction of the single-threaded filter time.
        if (n > 0) {
            Queued q{name, {}, k ? 4u : 8u, v.size(), static_cast<std::size_t>(std::min<hsize_t>(n, kChunk)),
                     level};
            q.bytes.resize(q.count * q.elem);
            if (k) {
                const double scale = kPow10[*k];
                for (std::size_t i = 0; i < v.size(); ++i) {
                    const auto c = static_cast<std::int32_t>(std::nearbyint(v[i] * scale));
                    std::memcpy(q.bytes.data() + 4 * i, &c, 4);
                }
            } else {
                std::memcpy(q.bytes.data(), v.data(), q.bytes.size());
            }
            queued_.push_back(std::move(q));
        }
        if (k) {
            attr(name, "decimal_scale", static_cast<double>(*k));
            attr(name, "encoding", "value = stored integer / 10^decimal_scale (exact)");
        }
        if (!unit.empty()) attr(name, "unit", unit);
    }
    void strings(const std::string& name, const std::vector<std::string>& v) {
        const hsize_t n = v.size();
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
        Handle ds(H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Dclose);
        if (ds < 0) throw StorageError(path_ + ": cannot create dataset " + name);
        std::vector<const char*> ptrs;
        for (const auto& s : v) ptrs.push_back(s.c_str());
        if (n > 0 && H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
            throw StorageError(path_ + ": writing " + name + " failed");
    }
    void attr(const std::string& obj, const std::string& key, const std::string& value) {
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle a(H5Acreate_by_name(file_, obj.c_str(), key.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT,
                                   H5P_DEFAULT),
                 H5Aclose);
        if (a < 0) throw StorageError(path_ + ": cannot write attribute " + obj + "@" + key);
        const char* p = value.c_str();
        H5Awrite(a, type, &p);
    }
    void attr(const std::string& obj, const std::string& key, double value) {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle a(H5Acreate_by_name(file_, obj.c_str(), key.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT),
                 H5Aclose);
        if (a < 0) throw StorageError(path_ + ": cannot write attribute " + obj + "@" + key);
        H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
    }

  private:
    std::string path_;
    std::vector<Queued> queued_;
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
    w.attr(r, "software_version", kVersion);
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
    w.attr("/results", "software_version", kVersion);
    w.attr("/results", "analysis_rate_hz", result->fs);
    w.group("/results/conventions");
    for (const auto& [k, v] : result->conventions.describe()) w.attr("/results/conventions", k, v);
    std::vector<std::string> ids, units, reasons;
    Series values;
    for (const auto& [id, m] : result->measures.items()) {
        ids.push_back(id);
        units.push_back(m.unit);
        reasons.push_back(m.reason);
        values.push_back(m.value.value_or(std::nan("")));
    }
    w.strings("/results/measure_id", ids);
    w.strings("/results/measure_unit", units);
    w.strings("/results/measure_reason", reasons);
    w.series("/results/measure_value", values, "");
    std::vector<std::string> q;
    for (const auto& f : result->quality.flags)
        q.push_back(f.id + "|" + toString(f.severity) + "|" + std::to_string(f.count) + "|" +
                    num(f.first_time) + "|" + f.message);
    w.strings("/results/quality", q);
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
    }
}

}  // namespace

void writeTrialFile(const std::string& path, const Recording& rec, const TrialInfo& info,
                    const TrialResult* result) {
    std::unique_lock<std::recursive_mutex> lock(hdf5Lock());
    quietHdf5();
    std::string bytes;
    {
        Writer w(path);
        writeHeader(w, rec, info);
        writeRecording(w, rec);
        if (result) writeResults(w, *result);
        bytes = w.image(lock);
    }
    lock.unlock();  // the disk write needs no HDF5
    writeFileAtomically(path, bytes);
}

void rewriteTrialResults(const std::string& path, const Recording& rec, const TrialInfo& info,
                         const TrialResult& result) {
    std::unique_lock<std::recursive_mutex> lock(hdf5Lock());
    quietHdf5();
    std::string bytes;
    {
        Handle src(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
        if (src < 0) throw ReadError(path, "offset 0", "not a readable HDF5 file");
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
        bytes = w.image(lock);
    }
    lock.unlock();
    writeFileAtomically(path, bytes);
}

namespace {

class Reader {
  public:
    explicit Reader(const std::string& path) : path_(path) {
        file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        if (file_ < 0) throw ReadError(path, "offset 0", "not a readable HDF5 file");
    }
    ~Reader() {
        if (file_ >= 0) H5Fclose(file_);
    }
    bool exists(const std::string& obj) const {
        // Check each path component so that a missing parent is not an error.
        std::size_t pos = 1;
        while (true) {
            pos = obj.find('/', pos);
            const std::string part = obj.substr(0, pos);
            if (H5Lexists(file_, part.c_str(), H5P_DEFAULT) <= 0) return false;
            if (pos == std::string::npos) return true;
            ++pos;
        }
    }
    Series series(const std::string& name, bool required = true) const {
        if (!exists(name)) {
            if (required) throw ReadError(path_, name, "missing dataset: expected a 1-D float64 series");
            return {};
        }
        Handle ds(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (ds < 0) throw ReadError(path_, name, "not a dataset");
        Handle space(H5Dget_space(ds), H5Sclose);
        if (H5Sget_simple_extent_ndims(space) != 1) throw ReadError(path_, name, "expected a 1-D dataset");
        hsize_t n = 0;
        H5Sget_simple_extent_dims(space, &n, nullptr);
        if (n > (hsize_t{1} << 32)) throw ReadError(path_, name, "absurd length " + std::to_string(n));
        Series v(n);
        if (n > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
            throw ReadError(path_, name, "cannot read the data (corrupt or not numeric)");
        // Integer storage (schema 2): value = stored / 10^decimal_scale, exactly as written.
        if (const auto k = attrNumber(name, "decimal_scale")) {
            if (!(*k >= 0 && *k <= 9 && *k == std::floor(*k)))
                throw ReadError(path_, name + "@decimal_scale",
                                "expected an integer 0..9, found " + std::to_string(*k));
            const double scale = kPow10[static_cast<int>(*k)];
            for (double& x : v) x /= scale;
        }
        return v;
    }
    std::vector<std::string> strings(const std::string& name) const {
        if (!exists(name)) return {};
        Handle ds(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
        Handle space(H5Dget_space(ds), H5Sclose);
        hsize_t n = 0;
        H5Sget_simple_extent_dims(space, &n, nullptr);
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        std::vector<char*> ptrs(n, nullptr);
        if (n > 0 && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
            throw ReadError(path_, name, "cannot read strings");
        std::vector<std::string> out;
        for (char* p : ptrs) out.emplace_back(p ? p : "");
        if (n > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, ptrs.data());
        return out;
    }
    std::optional<std::string> attrString(const std::string& obj, const std::string& key) const {
        if (obj != "/" && !exists(obj)) return std::nullopt;
        if (H5Aexists_by_name(file_, obj.c_str(), key.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
        Handle a(H5Aopen_by_name(file_, obj.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        Handle ftype(H5Aget_type(a), H5Tclose);
        if (H5Tget_class(ftype) != H5T_STRING) return std::nullopt;
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        char* p = nullptr;
        if (H5Aread(a, type, &p) < 0) return std::nullopt;
        std::string s = p ? p : "";
        H5free_memory(p);
        return s;
    }
    std::optional<double> attrNumber(const std::string& obj, const std::string& key) const {
        if (obj != "/" && !exists(obj)) return std::nullopt;
        if (H5Aexists_by_name(file_, obj.c_str(), key.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
        Handle a(H5Aopen_by_name(file_, obj.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        double v = 0;
        if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) return std::nullopt;
        return v;
    }
    std::vector<std::pair<std::string, std::string>> stringAttrs(const std::string& obj) const {
        std::vector<std::pair<std::string, std::string>> out;
        if (!exists(obj)) return out;
        Handle o(H5Oopen(file_, obj.c_str(), H5P_DEFAULT), H5Oclose);
        H5O_info_t info;
        H5Oget_info2(o, &info, H5O_INFO_NUM_ATTRS);
        for (hsize_t i = 0; i < info.num_attrs; ++i) {
            char name[512];
            if (H5Aget_name_by_idx(o, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name, sizeof name,
                                   H5P_DEFAULT) < 0 &&
                H5Aget_name_by_idx(o, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT) < 0)
                continue;
            if (auto v = attrString(obj, name)) out.emplace_back(name, *v);
        }
        return out;
    }

  private:
    std::string path_;
    hid_t file_ = -1;
};

}  // namespace

TrialFileContents readTrialFile(const std::string& path, bool withTruth) {
    const std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    quietHdf5();
    Reader r(path);
    TrialFileContents c;
    const auto schema = r.attrString("/", "schema");
    if (!schema || *schema != "swaylab-trial")
        throw ReadError(path, "/@schema", "not a SwayLab trial file (expected schema 'swaylab-trial')");
    c.schema_version = static_cast<int>(r.attrNumber("/", "schema_version").value_or(0));
    if (c.schema_version < 1 || c.schema_version > kTrialSchemaVersion)
        throw ReadError(path, "/@schema_version",
                        "unsupported schema version " + std::to_string(c.schema_version) +
                            " (this build reads 1.." + std::to_string(kTrialSchemaVersion) + ")");
    c.software_version = r.attrString("/", "software_version").value_or("");
    auto& info = c.info;
    info.uuid = r.attrString("/", "uuid").value_or("");
    info.patient_id = r.attrString("/", "patient_id").value_or("");
    info.protocol = r.attrString("/", "protocol").value_or("");
    info.condition = r.attrString("/", "condition").value_or("");
    info.repetition = static_cast<int>(r.attrNumber("/", "repetition").value_or(1));
    info.status = r.attrString("/", "status").value_or("complete");
    info.device = r.attrString("/", "device").value_or("");
    info.recorded_utc = r.attrString("/", "recorded_utc").value_or("");
    info.examiner = r.attrString("/", "examiner").value_or("");
    info.notes = r.attrString("/", "notes").value_or("");
    Recording& rec = c.recording;
    rec.condition = info.condition;
    rec.subject.height_m = r.attrNumber("/subject", "height_m");
    rec.subject.mass_kg = r.attrNumber("/subject", "mass_kg");
    rec.subject.age_years = r.attrNumber("/subject", "age_years");
    rec.subject.sex = r.attrString("/subject", "sex").value_or("");
    for (auto& [k, v] : r.stringAttrs("/metadata")) rec.metadata[k] = v;
    if (!r.exists("/raw")) throw ReadError(path, "/raw", "missing group: expected the raw channels");
    rec.fs = r.attrNumber("/raw", "plate_rate_hz").value_or(0.0);
    rec.time = r.series("/raw/time", false);
    for (int p = 0; r.exists("/raw/plate" + std::to_string(p)); ++p) {
        const std::string g = "/raw/plate" + std::to_string(p);
        SixAxis s;
        s.fx = r.series(g + "/fx");
        s.fy = r.series(g + "/fy");
        s.fz = r.series(g + "/fz");
        s.mx = r.series(g + "/mx");
        s.my = r.series(g + "/my");
        s.mz = r.series(g + "/mz");
        const std::size_t n = s.fz.size();
        for (const Series* x : {&s.fx, &s.fy, &s.mx, &s.my, &s.mz})
            if (x->size() != n) throw ReadError(path, g, "plate channels differ in length");
        PlateGeometry geo;
        geo.surface_from_origin_ap = r.attrNumber(g, "surface_from_origin_ap_m").value_or(0);
        geo.surface_from_origin_ml = r.attrNumber(g, "surface_from_origin_ml_m").value_or(0);
        geo.surface_from_origin_down = r.attrNumber(g, "surface_from_origin_down_m").value_or(0);
        geo.length_ap = r.attrNumber(g, "length_ap_m").value_or(0.5);
        geo.width_ml = r.attrNumber(g, "width_ml_m").value_or(0.5);
        geo.centre_ap = r.attrNumber(g, "centre_ap_m").value_or(0);
        geo.centre_ml = r.attrNumber(g, "centre_ml_m").value_or(0);
        rec.plates.push_back(std::move(s));
        rec.geometry.push_back(geo);
    }
    rec.cop_ap = r.series("/raw/cop_ap", false);
    rec.cop_ml = r.series("/raw/cop_ml", false);
    if (r.exists("/raw/load_cells")) {
        LoadCells lc;
        lc.tl = r.series("/raw/load_cells/tl");
        lc.tr = r.series("/raw/load_cells/tr");
        lc.bl = r.series("/raw/load_cells/bl");
        lc.br = r.series("/raw/load_cells/br");
        lc.width_ml = r.attrNumber("/raw/load_cells", "width_ml_m").value_or(lc.width_ml);
        lc.length_ap = r.attrNumber("/raw/load_cells", "length_ap_m").value_or(lc.length_ap);
        rec.load_cells = std::move(lc);
    }
    if (r.exists("/raw/imu")) {
        ImuData m;
        m.fs = r.attrNumber("/raw/imu", "rate_hz").value_or(0);
        m.time = r.series("/raw/imu/time", false);
        m.acc_ap = r.series("/raw/imu/acc_ap");
        m.acc_ml = r.series("/raw/imu/acc_ml");
        m.acc_v = r.series("/raw/imu/acc_v");
        m.gyro_ap = r.series("/raw/imu/gyro_ap", false);
        m.gyro_ml = r.series("/raw/imu/gyro_ml", false);
        m.gyro_v = r.series("/raw/imu/gyro_v", false);
        rec.imu = std::move(m);
    }
    for (int i = 0; r.exists("/raw/extra/" + std::to_string(i)); ++i) {
        const std::string d = "/raw/extra/" + std::to_string(i);
        rec.extra.push_back(
            {r.attrString(d, "name").value_or(""), r.attrString(d, "unit").value_or(""), r.series(d)});
    }
    if (withTruth) {
        rec.truth_com_ap = r.series("/truth/com_ap", false);
        rec.truth_com_ml = r.series("/truth/com_ml", false);
        rec.truth_cop_ap = r.series("/truth/cop_ap", false);
        rec.truth_cop_ml = r.series("/truth/cop_ml", false);
        rec.truth_theta_ap = r.series("/truth/theta_ap", false);
        rec.truth_theta_ml = r.series("/truth/theta_ml", false);
    }
    if (r.exists("/results")) {
        c.conventions = r.stringAttrs("/results/conventions");
        const auto ids = r.strings("/results/measure_id");
        const auto units = r.strings("/results/measure_unit");
        const auto reasons = r.strings("/results/measure_reason");
        const auto values = r.series("/results/measure_value");
        if (units.size() != ids.size() || reasons.size() != ids.size() || values.size() != ids.size())
            throw ReadError(path, "/results", "measure tables differ in length");
        for (std::size_t i = 0; i < ids.size(); ++i)
            c.measures.push_back({ids[i], units[i], reasons[i],
                                  std::isnan(values[i]) ? std::nullopt : std::optional<double>(values[i])});
        c.quality = r.strings("/results/quality");
        c.quality_spans.assign(c.quality.size(), {});
        if (r.exists("/results/quality_spans")) {  // (files from before they were stored: none)
            const auto spans = r.strings("/results/quality_spans");
            if (spans.size() != c.quality.size())
                throw ReadError(path, "/results/quality_spans", "one entry per quality flag");
            for (std::size_t i = 0; i < spans.size(); ++i) {
                const std::string& text = spans[i];
                for (std::size_t at = 0; at < text.size();) {
                    const std::size_t end = std::min(text.find(';', at), text.size());
                    TimeSpan t;
                    const char* b = text.data() + at;
                    const char* e = text.data() + end;
                    const auto r1 = std::from_chars(b, e, t.start_s);
                    const bool first = r1.ec == std::errc() && r1.ptr != e && *r1.ptr == ' ';
                    const auto r2 = first ? std::from_chars(r1.ptr + 1, e, t.end_s) : r1;
                    if (!first || r2.ec != std::errc() || r2.ptr != e)
                        throw ReadError(path, "/results/quality_spans",
                                        "\"start end\" pairs of seconds joined by ';', not \"" + text + "\"");
                    c.quality_spans[i].push_back(t);
                    at = end + 1;
                }
            }
        }
    }
    return c;
}

namespace {

// Parses "+x,-y,+z" into (index, sign) for ap, ml, v.
std::array<std::pair<int, double>, 3> parseAxes(const std::string& path, const std::string& spec) {
    std::array<std::pair<int, double>, 3> out{};
    std::vector<std::string> parts;
    std::string cur;
    for (char c : spec + ",") {
        if (c == ',') {
            parts.push_back(cur);
            cur.clear();
        } else if (c != ' ') {
            cur.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
        }
    }
    bool used[3] = {false, false, false};
    if (parts.size() != 3)
        throw ReadError(path, "--imu-axes", "expected three axes AP,ML,V such as +x,+y,+z");
    for (int k = 0; k < 3; ++k) {
        std::string p = parts[static_cast<std::size_t>(k)];
        double sign = 1;
        if (!p.empty() && (p[0] == '+' || p[0] == '-')) {
            sign = p[0] == '-' ? -1 : 1;
            p = p.substr(1);
        }
        if (p.size() != 1 || p[0] < 'x' || p[0] > 'z' || used[p[0] - 'x'])
            throw ReadError(path, "--imu-axes",
                            "expected each of x, y, z once with an optional sign, got '" + spec + "'");
        used[p[0] - 'x'] = true;
        out[static_cast<std::size_t>(k)] = {p[0] - 'x', sign};
    }
    // Sensor frames are right-handed, and so is (ap, v, ml): a mapping that is not would flip the
    // sign of the angular velocity.
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    const int order[3] = {0, 2, 1};  // rows ap, v, ml
    for (int r = 0; r < 3; ++r)
        m(r, out[static_cast<std::size_t>(order[r])].first) = out[static_cast<std::size_t>(order[r])].second;
    if (m.determinant() < 0)
        throw ReadError(path, "--imu-axes",
                        "'" + spec +
                            "' is a left-handed mapping: flip the sign of one axis (x forward, y right, z "
                            "down is +x,+y,-z)");
    return out;
}

}  // namespace

Recording readImuHdf5(const std::string& path, const std::string& axesSpec, const std::string& sensorWanted) {
    const std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    quietHdf5();
    const auto axes = parseAxes(path, axesSpec);
    Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (file < 0) throw ReadError(path, "offset 0", "not a readable HDF5 file");
    if (H5Lexists(file, "/Sensors", H5P_DEFAULT) <= 0)
        throw ReadError(path, "/Sensors",
                        "missing group: expected /Sensors/<id>/{Accelerometer,Gyroscope,Time}");
    Handle sensors(H5Gopen2(file, "/Sensors", H5P_DEFAULT), H5Gclose);
    hsize_t count = 0;
    H5Gget_num_objs(sensors, &count);
    if (count == 0) throw ReadError(path, "/Sensors", "no sensor in the file");
    std::string id = sensorWanted;
    if (id.empty()) {
        char name[256];
        H5Gget_objname_by_idx(sensors, 0, name, sizeof name);
        id = name;
    }
    const std::string g = "/Sensors/" + id;
    if (H5Lexists(file, g.c_str(), H5P_DEFAULT) <= 0) throw ReadError(path, g, "no such sensor");
    auto matrix = [&](const std::string& ds, bool required) -> std::vector<double> {
        const std::string p = g + "/" + ds;
        if (H5Lexists(file, p.c_str(), H5P_DEFAULT) <= 0) {
            if (required) throw ReadError(path, p, "missing dataset: expected N×3 float64");
            return {};
        }
        Handle d(H5Dopen2(file, p.c_str(), H5P_DEFAULT), H5Dclose);
        Handle space(H5Dget_space(d), H5Sclose);
        hsize_t dims[2] = {0, 0};
        const int nd = H5Sget_simple_extent_ndims(space);
        H5Sget_simple_extent_dims(space, dims, nullptr);
        const hsize_t cols = nd == 1 ? 1 : dims[1];
        if (nd < 1 || nd > 2 || (ds != "Time" && cols != 3))
            throw ReadError(path, p,
                            "expected an N×3 dataset, found " + std::to_string(nd) + " dimension(s)");
        if (dims[0] > (hsize_t{1} << 31)) throw ReadError(path, p, "absurd length");
        std::vector<double> v(dims[0] * cols);
        if (!v.empty() && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
            throw ReadError(path, p, "cannot read (corrupt or not numeric)");
        return v;
    };
    const auto acc = matrix("Accelerometer", true);
    const auto gyr = matrix("Gyroscope", false);
    const auto time = matrix("Time", false);
    const std::size_t n = acc.size() / 3;
    if (n < 2) throw ReadError(path, g + "/Accelerometer", "fewer than 2 samples");
    if (!gyr.empty() && gyr.size() != acc.size())
        throw ReadError(path, g + "/Gyroscope", "length differs from the accelerometer");
    ImuData m;
    if (time.size() == n) {
        std::vector<double> d;
        for (std::size_t i = 1; i < n; ++i) d.push_back(time[i] - time[i - 1]);
        std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
        const double med = d[d.size() / 2] * 1e-6;  // µs
        if (!(med > 0)) throw ReadError(path, g + "/Time", "time stamps do not increase");
        m.fs = std::round(1.0 / med * 1000.0) / 1000.0;
        for (std::size_t i = 0; i < n; ++i) m.time.push_back((time[i] - time[0]) * 1e-6);
    } else {
        throw ReadError(path, g + "/Time",
                        "missing or wrong-length Time dataset (µs), needed for the sample rate");
    }
    auto comp = [&](const std::vector<double>& v, std::size_t i, int k) {
        return axes[static_cast<std::size_t>(k)].second *
               v[i * 3 + static_cast<std::size_t>(axes[static_cast<std::size_t>(k)].first)];
    };
    for (std::size_t i = 0; i < n; ++i) {
        m.acc_ap.push_back(comp(acc, i, 0));
        m.acc_ml.push_back(comp(acc, i, 1));
        m.acc_v.push_back(comp(acc, i, 2));
        if (!gyr.empty()) {
            // ω in (ap, v, ml): the rate of the ap sway angle is −ω_ml, of the ml angle +ω_ap.
            m.gyro_ap.push_back(-comp(gyr, i, 1));
            m.gyro_ml.push_back(comp(gyr, i, 0));
            m.gyro_v.push_back(comp(gyr, i, 2));
        }
    }
    Recording r;
    r.imu = std::move(m);
    r.metadata["source.format"] = "imu-hdf5 (APDM layout)";
    r.metadata["source.file"] = path;
    r.metadata["imu.sensor"] = id;
    r.metadata["imu.axes"] = axesSpec;
    return r;
}

void registerStorageReaders() {
    registerReader({"h5",
                    "HDF5: SwayLab trial file, or an IMU recording in the APDM layout",
                    [](const std::string&, const std::string& head) { return looksHdf5(head); },
                    [](const std::string& path, const ReadOptions& opt) {
                        const std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
                        quietHdf5();
                        bool apdm = false;
                        {
                            Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
                            if (f < 0) throw ReadError(path, "offset 0", "not a readable HDF5 file");
                            apdm = H5Lexists(f, "/Sensors", H5P_DEFAULT) > 0 && H5Aexists(f, "schema") <= 0;
                        }
                        return apdm ? readImuHdf5(path, opt.imu_axes, opt.imu_sensor)
                                    : readTrialFile(path).recording;
                    },
                    {}});
}

}  // namespace swaylab
