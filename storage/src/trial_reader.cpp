// The trial-file reader (schema: docs/trial-file.md).
#include "swaylab/storage/trial_file.h"

#include <charconv>
#include <cmath>
#include <optional>

#include "hdf5_common.h"
#include "swaylab/devices/reader.h"
#include "swaylab/storage/results_json.h"

namespace swaylab {

namespace {

// Reads the objects of an open trial file, checking every declared size against the file's before
// allocating for it.
class Reader {
  public:
    /// `fixedOnly`: the file is sealed as storing fixed-length strings only; a variable-length one
    /// is then refused, never read (it would come from HDF5's global heap).
    Reader(hid_t file, const std::string& path, std::size_t fileBytes, bool fixedOnly = false)
        : path_(path), file_(file), fileBytes_(fileBytes), fixedOnly_(fixedOnly) {}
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
        h5::Handle ds(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (ds < 0) throw ReadError(path_, name, "not a dataset");
        h5::Handle space(H5Dget_space(ds), H5Sclose);
        if (H5Sget_simple_extent_ndims(space) != 1) throw ReadError(path_, name, "expected a 1-D dataset");
        hsize_t n = 0;
        H5Sget_simple_extent_dims(space, &n, nullptr);
        // A compressed dataset expands at most ~1032:1 (deflate's limit); an uncompressed one is
        // as large as its elements. Anything beyond is a damaged or hostile file.
        const hsize_t stored = H5Dget_storage_size(ds);
        h5::Handle type(H5Dget_type(ds), H5Tclose);
        const std::size_t elem = std::max<std::size_t>(1, H5Tget_size(type));
        if (n > kMaxSamples ||
            static_cast<double>(n) * static_cast<double>(elem) >
                1100.0 * static_cast<double>(std::min<hsize_t>(stored, fileBytes_)) + 65536.0)
            throw ReadError(path_, name,
                            "declares " + std::to_string(n) + " samples but the file holds " +
                                std::to_string(stored) + " bytes for them: damaged or not a trial file");
        Series v(n);
        if (n > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
            throw ReadError(path_, name, "cannot read the data (corrupt or not numeric)");
        // Integer storage (schema 2): value = stored / 10^decimal_scale, exactly as written.
        if (const auto k = attrNumber(name, "decimal_scale")) {
            if (!(*k >= 0 && *k <= 9 && *k == std::floor(*k)))
                throw ReadError(path_, name + "@decimal_scale",
                                "expected an integer 0..9, found " + std::to_string(*k));
            const double scale = h5::kPow10[static_cast<int>(*k)];
            for (double& x : v) x /= scale;
        }
        return v;
    }
    std::vector<std::string> strings(const std::string& name) const {
        if (!exists(name)) return {};
        h5::Handle ds(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (ds < 0) throw ReadError(path_, name, "not a dataset");
        h5::Handle space(H5Dget_space(ds), H5Sclose);
        hsize_t n = 0;
        if (H5Sget_simple_extent_ndims(space) != 1 || H5Sget_simple_extent_dims(space, &n, nullptr) < 0 ||
            n > fileBytes_ / 8)
            throw ReadError(path_, name, "expected a list of strings as long as the file can hold");
        h5::Handle ftype(H5Dget_type(ds), H5Tclose);
        if (H5Tget_class(ftype) != H5T_STRING) throw ReadError(path_, name, "expected a list of strings");
        std::vector<std::string> out;
        if (const std::size_t size = fixedSize(ftype, name)) {
            // Fixed-length: n × size bytes from the dataset's own storage, at most the file's size.
            if (n * size > fileBytes_) throw ReadError(path_, name, "declares more text than the file holds");
            h5::Handle type(memoryString(size), H5Tclose);
            std::string buf(static_cast<std::size_t>(n) * size, '\0');
            if (n > 0 && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
                throw ReadError(path_, name, "cannot read strings");
            for (std::size_t i = 0; i < n; ++i) out.push_back(unpad(buf.data() + i * size, size));
            return out;
        }
        h5::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        std::vector<char*> ptrs(n, nullptr);
        if (n > 0 && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
            throw ReadError(path_, name, "cannot read strings");
        for (char* p : ptrs) out.emplace_back(p ? p : "");
        if (n > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, ptrs.data());
        return out;
    }
    /// The size of a fixed-length string type; 0 for a variable-length one, which a file sealed as
    /// having none must not hold (ReadError: damage).
    std::size_t fixedSize(hid_t ftype, const std::string& where) const {
        if (H5Tis_variable_str(ftype) > 0) {
            if (fixedOnly_)
                throw ReadError(path_, where,
                                "damaged: a variable-length string in a file sealed as having none");
            return 0;
        }
        const std::size_t size = H5Tget_size(ftype);
        if (size == 0 || size > fileBytes_)
            throw ReadError(path_, where, "damaged: a string larger than the file");
        return size;
    }
    static hid_t memoryString(std::size_t size) {  // a new type id: the caller closes it
        const hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, size);
        H5Tset_strpad(type, H5T_STR_NULLPAD);
        H5Tset_cset(type, H5T_CSET_UTF8);
        return type;
    }
    static std::string unpad(const char* p, std::size_t size) {
        std::size_t n = 0;
        while (n < size && p[n] != '\0') ++n;
        return std::string(p, n);
    }
    std::optional<std::string> attrString(const std::string& obj, const std::string& key) const {
        if (obj != "/" && !exists(obj)) return std::nullopt;
        if (H5Aexists_by_name(file_, obj.c_str(), key.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
        h5::Handle a(H5Aopen_by_name(file_, obj.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        h5::Handle ftype(H5Aget_type(a), H5Tclose);
        if (H5Tget_class(ftype) != H5T_STRING) return std::nullopt;
        if (H5Sget_simple_extent_npoints(h5::Handle(H5Aget_space(a), H5Sclose)) != 1)
            throw ReadError(path_, obj + "@" + key, "expected one string");
        if (const std::size_t size = fixedSize(ftype, obj + "@" + key)) {
            h5::Handle type(memoryString(size), H5Tclose);
            std::string buf(size, '\0');
            if (H5Aread(a, type, buf.data()) < 0) return std::nullopt;
            return unpad(buf.data(), size);
        }
        h5::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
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
        h5::Handle a(H5Aopen_by_name(file_, obj.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        double v = 0;
        if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) return std::nullopt;
        return v;
    }
    std::vector<std::pair<std::string, std::string>> stringAttrs(const std::string& obj) const {
        std::vector<std::pair<std::string, std::string>> out;
        if (!exists(obj)) return out;
        h5::Handle o(H5Oopen(file_, obj.c_str(), H5P_DEFAULT), H5Oclose);
        H5O_info_t info;
        if (H5Oget_info2(o, &info, H5O_INFO_NUM_ATTRS) < 0)
            throw ReadError(path_, obj, "damaged: its attributes cannot be listed");
        // A damaged header may declare billions of attributes: each failed lookup costs HDF5 an error
        // stack, so a count beyond what the file can hold, or one lookup that fails, is damage.
        if (info.num_attrs > fileBytes_ / 16)
            throw ReadError(path_, obj,
                            "damaged: declares " + std::to_string(info.num_attrs) + " attributes");
        for (hsize_t i = 0; i < info.num_attrs; ++i) {
            char name[512];
            if (H5Aget_name_by_idx(o, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name, sizeof name,
                                   H5P_DEFAULT) < 0 &&
                H5Aget_name_by_idx(o, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT) < 0)
                throw ReadError(path_, obj, "damaged: attribute " + std::to_string(i) + " cannot be read");
            if (auto v = attrString(obj, name)) out.emplace_back(name, *v);
        }
        return out;
    }

  private:
    static constexpr hsize_t kMaxSamples = hsize_t{1} << 28;  // 3 days at 1 kHz, 2 GiB as doubles
    std::string path_;
    hid_t file_;
    std::size_t fileBytes_;
    bool fixedOnly_ = false;
};

}  // namespace

namespace {
// One stored flag: "id|severity|count|first_time_s|message", its coded text (JSON, may be empty)
// and its spans ("start end" pairs of seconds joined by ';', may be empty).
QualityFlag parseFlag(const std::string& path, const std::string& row, const std::string& text,
                      const std::string& spans) {
    QualityFlag f;
    std::vector<std::string> parts;
    std::size_t at = 0;
    for (int k = 0; k < 4; ++k) {
        const std::size_t bar = row.find('|', at);
        if (bar == std::string::npos)
            throw ReadError(path, "/results/quality",
                            "\"id|severity|count|first_time_s|message\", not \"" + row + "\"");
        parts.push_back(row.substr(at, bar - at));
        at = bar + 1;
    }
    f.id = parts[0];
    f.severity = parts[1] == "error"  ? Severity::Error
                 : parts[1] == "info" ? Severity::Info
                                      : Severity::Warning;
    std::from_chars(parts[2].data(), parts[2].data() + parts[2].size(), f.count);
    std::from_chars(parts[3].data(), parts[3].data() + parts[3].size(), f.first_time);
    f.text = text.empty() ? Text(row.substr(at)) : textFromJson(text);
    for (std::size_t p = 0; p < spans.size();) {
        const std::size_t end = std::min(spans.find(';', p), spans.size());
        TimeSpan t;
        const char* b = spans.data() + p;
        const char* e = spans.data() + end;
        const auto r1 = std::from_chars(b, e, t.start_s);
        const bool first = r1.ec == std::errc() && r1.ptr != e && *r1.ptr == ' ';
        const auto r2 = first ? std::from_chars(r1.ptr + 1, e, t.end_s) : r1;
        if (!first || r2.ec != std::errc() || r2.ptr != e)
            throw ReadError(path, "/results/quality_spans",
                            "\"start end\" pairs of seconds joined by ';', not \"" + spans + "\"");
        f.spans.push_back(t);
        p = end + 1;
    }
    return f;
}
}  // namespace

namespace {
TrialFileContents readContents(const Reader& r, const std::string& path, bool withTruth) {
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
        // Coded reasons (written since texts were coded); an older file's English as plain text.
        const auto reasonTexts = r.strings("/results/measure_reason_text");
        if (!reasonTexts.empty() && reasonTexts.size() != ids.size())
            throw ReadError(path, "/results/measure_reason_text", "one entry per measure");
        for (std::size_t i = 0; i < ids.size(); ++i) {
            Text why = reasonTexts.empty() || reasonTexts[i].empty() ? Text(reasons[i])
                                                                     : textFromJson(reasonTexts[i]);
            c.measures.push_back({ids[i], units[i], std::move(why),
                                  std::isnan(values[i]) ? std::nullopt : std::optional<double>(values[i])});
        }
        const auto flags = r.strings("/results/quality");
        const auto texts = r.strings("/results/quality_text");
        const auto spans = r.strings("/results/quality_spans");
        if (!texts.empty() && texts.size() != flags.size())
            throw ReadError(path, "/results/quality_text", "one entry per quality flag");
        if (!spans.empty() && spans.size() != flags.size())
            throw ReadError(path, "/results/quality_spans", "one entry per quality flag");
        for (std::size_t i = 0; i < flags.size(); ++i)
            c.quality.push_back(parseFlag(path, flags[i], texts.empty() ? std::string() : texts[i],
                                          spans.empty() ? std::string() : spans[i]));
    }
    return c;
}
}  // namespace

TrialFileContents readTrialFile(const std::string& path, bool withTruth, TrialSource source) {
    const std::lock_guard<std::recursive_mutex> lock(h5::lock());
    h5::quiet();
    try {
        const h5::SafeFile file(
            path, kMaxTrialFileBytes,
            [&](hid_t f) { (void)readContents(Reader(f, path, kMaxTrialFileBytes), path, withTruth); },
            source == TrialSource::Outside);
        return readContents(Reader(file.id(), path, file.size(), file.fixedStrings()), path, withTruth);
    } catch (const std::bad_alloc&) {
        throw ReadError(path, "", "out of memory reading it (damaged, or larger than this machine can hold)");
    }
}

}  // namespace swaylab
