#include "swaylab/storage/exports.h"

#include <QCryptographicHash>
#include <QDate>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "swaylab/core/dsp.h"
#include "swaylab/core/version.h"
#include "swaylab/storage/atomic_file.h"
#include "swaylab/storage/trial_file.h"

#include <charconv>

namespace swaylab {

namespace {
std::string csvNumber(double v) {
    if (!std::isfinite(v)) return "";
    // The shortest text that reads back as the same double: a device's samples exactly as stored.
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace

namespace {
std::string csvTable(const std::vector<std::pair<std::string, const Series*>>& cols, std::size_t n) {
    std::string out;
    out.reserve(n * cols.size() * 12 + 256);
    for (std::size_t c = 0; c < cols.size(); ++c) out += (c ? "," : "") + cols[c].first;
    out += "\n";
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < cols.size(); ++c) {
            if (c) out += ',';
            const Series& s = *cols[c].second;
            if (i < s.size()) out += csvNumber(s[i]);
        }
        out += '\n';
    }
    return out;
}

// An IMU recorded alone: one row per IMU sample, the raw channels, the tilt-corrected sway angle
// and the IMU COM (when the height is known), on the IMU's own time axis.
std::string imuCsv(const ImuData& imu, const TrialResult& r) {
    const std::size_t n = imu.size();
    Series time = imu.time;
    if (time.size() != n) {
        time.resize(n);
        for (std::size_t i = 0; i < n; ++i) time[i] = static_cast<double>(i) / imu.fs;
    }
    std::vector<std::pair<std::string, const Series*>> cols = {{"time[s]", &time},
                                                               {"acc_ap[m/s^2]", &imu.acc_ap},
                                                               {"acc_ml[m/s^2]", &imu.acc_ml},
                                                               {"acc_v[m/s^2]", &imu.acc_v}};
    if (imu.hasGyro())
        for (const auto& c :
             std::vector<std::pair<std::string, const Series*>>{{"gyro_ap[rad/s]", &imu.gyro_ap},
                                                                {"gyro_ml[rad/s]", &imu.gyro_ml},
                                                                {"gyro_v[rad/s]", &imu.gyro_v}})
            cols.push_back(c);
    if (r.imu) {
        cols.push_back({"imu_angle_ap[rad]", &r.imu->theta_ap});
        cols.push_back({"imu_angle_ml[rad]", &r.imu->theta_ml});
        if (const ComEstimate* ic = r.comMethod("imu")) {
            cols.push_back({"imu_com_ap[m]", &ic->ap});
            cols.push_back({"imu_com_ml[m]", &ic->ml});
        }
    }
    return csvTable(cols, n);
}
}  // namespace

std::string trialCsv(const Recording& rec, const TrialResult& r) {
    if (rec.samples() == 0 && rec.imu && rec.imu->size() > 0) return imuCsv(*rec.imu, r);
    // Irregular stamps: the rows of the uniform grid the analysis used.
    if (const auto uniform = uniformOnStamps(rec)) return trialCsv(*uniform, r);
    std::vector<std::pair<std::string, const Series*>> cols;
    std::vector<Series> owned;
    owned.reserve(64);
    const std::size_t n = rec.samples();
    Series time = rec.time;
    if (time.size() != n) {
        time.resize(n);
        for (std::size_t i = 0; i < n; ++i) time[i] = static_cast<double>(i) / rec.fs;
    }
    cols.push_back({"time[s]", &time});
    // C3D plates are written in the file's lab frame from the extra channels (fp<i>_*).
    const bool labFramePlates =
        rec.metadata.count("source.format") && rec.metadata.at("source.format") == "c3d";
    for (std::size_t p = 0; p < rec.plates.size() && !labFramePlates; ++p) {
        const std::string pre = rec.plates.size() > 1 ? "fp" + std::to_string(p + 1) + "_" : "";
        const auto& s = rec.plates[p];
        cols.push_back({pre + "fx[N]", &s.fx});
        cols.push_back({pre + "fy[N]", &s.fy});
        cols.push_back({pre + "fz[N]", &s.fz});
        cols.push_back({pre + "mx[N.m]", &s.mx});
        cols.push_back({pre + "my[N.m]", &s.my});
        cols.push_back({pre + "mz[N.m]", &s.mz});
    }
    if (rec.load_cells && rec.load_cells->size() == n) {
        const LoadCells& c = *rec.load_cells;
        for (const auto& [name, s] :
             {std::pair{"tl[N]", &c.tl}, {"tr[N]", &c.tr}, {"bl[N]", &c.bl}, {"br[N]", &c.br}})
            cols.push_back({name, s});
    }
    for (const auto& e : rec.extra)
        if (e.values.size() == n)
            cols.push_back({e.name + (e.unit.empty() ? "" : "[" + e.unit + "]"), &e.values});
    // The IMU's raw channels at its own rate, with its own time column (row i: IMU sample i; the
    // table is as long as the longer of the two).
    std::size_t rows = n;
    if (rec.imu && rec.imu->size() > 0) {
        const ImuData& m = *rec.imu;
        Series imuTime = m.time;
        if (imuTime.size() != m.size()) {
            imuTime.resize(m.size());
            const double t0 = time.empty() ? 0.0 : time.front();
            for (std::size_t i = 0; i < m.size(); ++i) imuTime[i] = t0 + static_cast<double>(i) / m.fs;
        }
        owned.push_back(std::move(imuTime));
        cols.push_back({"imu_time[s]", &owned.back()});
        cols.push_back({"acc_ap[m/s^2]", &m.acc_ap});
        cols.push_back({"acc_ml[m/s^2]", &m.acc_ml});
        cols.push_back({"acc_v[m/s^2]", &m.acc_v});
        if (m.hasGyro()) {
            cols.push_back({"gyro_ap[rad/s]", &m.gyro_ap});
            cols.push_back({"gyro_ml[rad/s]", &m.gyro_ml});
            cols.push_back({"gyro_v[rad/s]", &m.gyro_v});
        }
        rows = std::max(rows, m.size());
    }
    // Derived series on the raw time base (empty cells outside the analysed stretch).
    const auto offset = static_cast<std::size_t>(std::llround(r.start_time * rec.fs));
    // `s` from plate sample `at` on, shown in the plate samples [lo, hi) only.
    auto placeFrom = [&](const Series& s, std::size_t at, std::size_t lo = 0,
                         std::size_t hi = std::numeric_limits<std::size_t>::max()) -> const Series* {
        Series full(n, std::nan(""));
        if (std::abs(r.fs - rec.fs) < 1e-9)
            for (std::size_t i = 0; i < s.size() && at + i < n; ++i)
                if (at + i >= lo && at + i < hi) full[at + i] = s[i];
        owned.push_back(std::move(full));
        return &owned.back();
    };
    auto place = [&](const Series& s) { return placeFrom(s, offset); };
    if (!r.cop.ap.empty()) {
        // COP cells are empty where the load was too low.
        Series ap = r.cop.ap, ml = r.cop.ml;
        for (std::size_t i = 0; i < ap.size() && i < r.cop.valid.size(); ++i)
            if (!r.cop.valid[i]) ap[i] = ml[i] = std::nan("");
        cols.push_back({"cop_ap[m]", place(ap)});
        cols.push_back({"cop_ml[m]", place(ml)});
    }
    for (const auto& c : r.com) {
        cols.push_back({"com_ap_" + c.method + "[m]", place(c.ap)});
        cols.push_back({"com_ml_" + c.method + "[m]", place(c.ml)});
    }
    if (r.imu && !r.cop.ap.empty()) {
        // The IMU where it recorded (placed by its stamps, analysis.cpp): empty cells elsewhere.
        const auto imuAt =
            static_cast<std::size_t>(std::max<long long>(0, std::llround(r.imu->start_s * rec.fs)));
        const std::size_t imuEnd =
            imuAt + static_cast<std::size_t>(
                        std::llround(static_cast<double>(r.imu->theta_ap.size()) / r.imu->fs * rec.fs));
        cols.push_back(
            {"imu_angle_ap[rad]", placeFrom(dsp::resample(r.imu->theta_ap, r.imu->fs, r.fs), imuAt)});
        cols.push_back(
            {"imu_angle_ml[rad]", placeFrom(dsp::resample(r.imu->theta_ml, r.imu->fs, r.fs), imuAt)});
        if (const ComEstimate* ic = r.comMethod("imu")) {
            cols.push_back({"imu_com_ap[m]", placeFrom(ic->ap, offset, imuAt, imuEnd)});
            cols.push_back({"imu_com_ml[m]", placeFrom(ic->ml, offset, imuAt, imuEnd)});
        }
    }
    return csvTable(cols, rows);
}

namespace {
QString csvText(QString s) {
    if (s.contains(',') || s.contains('"') || s.contains('\n')) s = '"' + s.replace('"', "\"\"") + '"';
    return s;
}
}  // namespace

QString patientPseudonym(const Study& study, qint64 patientId) {
    const QString saltPath = study.dir() + QStringLiteral("/.pseudonym-salt");
    QByteArray salt;
    QFile f(saltPath);
    if (f.open(QIODevice::ReadOnly)) salt = f.readAll();
    if (salt.size() < 16) {
        salt.resize(32);
        for (auto& c : salt) c = static_cast<char>(QRandomGenerator::system()->generate() & 0xff);
        writeFileAtomically(saltPath.toStdString(), salt.toStdString());
    }
    const QByteArray h = QCryptographicHash::hash(
        salt + QByteArray::number(static_cast<qlonglong>(patientId)), QCryptographicHash::Sha256);
    return QStringLiteral("P-") + QString::fromLatin1(h.toHex().left(10)).toUpper();
}

ExportSummary exportStudy(const Study& study, const QString& out, const ExportOptions& opt,
                          const std::function<bool(std::size_t, std::size_t)>& progress) {
    const BatchLock lock(study, QStringLiteral("an export"));
    ExportSummary sum;
    if (!QDir().mkpath(out + QStringLiteral("/trials")))
        throw StorageError((out + ": cannot create the export folder").toStdString());
    for (const QString& d : {out, out + QStringLiteral("/trials")})
        QFile::setPermissions(
            d, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);  // 0700
    // A deleted patient's trials are not exported (their rows stay in the registry for a restore).
    std::set<qint64> deleted;
    for (const Patient& p : study.deletedPatients()) deleted.insert(p.id);
    std::vector<TrialRow> rows;
    for (auto& t : study.listTrials()) {
        if (deleted.count(t.patient_id))
            ++sum.deletedPatientTrials;
        else
            rows.push_back(std::move(t));
    }
    // A condition code (eo-firm, single-leg-left, …) is exported as it is; anonymised, free text is not.
    static const QRegularExpression code(QStringLiteral("^[a-z0-9]+(-[a-z0-9]+)*$"));
    auto condition = [&](const QString& c) {
        return !opt.anonymise || opt.freeTextConditions || c.isEmpty() ||
                       (c.size() <= 32 && code.match(c).hasMatch())
                   ? c
                   : QStringLiteral("other");
    };
    std::map<qint64, std::optional<Patient>> patients;
    std::map<qint64, QString> firstVisit;
    for (const auto& t : rows) {
        if (!patients.count(t.patient_id)) patients[t.patient_id] = study.patient(t.patient_id);
        QString& fv = firstVisit[t.patient_id];
        if (fv.isEmpty() || t.recorded_utc.left(10) < fv) fv = t.recorded_utc.left(10);
    }
    QJsonArray results;
    QString summary =
        QStringLiteral(
            "trial,patient,age_years,sex,height_cm,mass_kg,%1protocol,condition,repetition,status,review,"
            "duration_s,"
            "cop.ellipse_area_95[m^2],cop.mean_velocity[m/s],cop.mean_power_frequency[Hz],cop.path_length[m],"
            "com.equilibrium_score[1]\n")
            .arg(opt.anonymise ? QStringLiteral("days_since_first_visit,")
                               : QStringLiteral("mrn,name,recorded_utc,"));
    std::size_t done = 0;
    for (const auto& t : rows) {
        if (progress && !progress(done, rows.size())) break;
        ++done;
        TrialFileContents c;
        try {
            c = readTrialFile(study.trialPath(t.uuid).toStdString(), true, TrialSource::OwnStudy);
        } catch (const std::exception& e) {
            sum.errors.push_back(e.what());
            continue;
        }
        const auto& p = patients[t.patient_id];
        const QDate day = QDate::fromString(t.recorded_utc.left(10), Qt::ISODate);
        const int age = p ? ageYears(p->birth_date, day) : -1;
        QJsonObject o;
        o["trial"] = t.uuid;
        o["patient"] =
            opt.anonymise ? QJsonValue(patientPseudonym(study, t.patient_id)) : QJsonValue(t.patient_id);
        if (!opt.anonymise && p) {
            o["mrn"] = p->mrn;
            o["name"] = p->name;
            o["birth_date"] = p->birth_date;
            o["recorded_utc"] = t.recorded_utc;
        }
        const int days =
            static_cast<int>(QDate::fromString(firstVisit[t.patient_id], Qt::ISODate).daysTo(day));
        if (opt.anonymise) o["days_since_first_visit"] = days;
        o["age_years"] = age >= 0 ? QJsonValue(age) : QJsonValue();
        o["sex"] = p ? p->sex : QString();
        o["height_cm"] = p ? p->height_cm : 0;
        o["mass_kg"] = p ? p->mass_kg : 0;
        o["protocol"] = t.protocol;
        o["condition"] = condition(t.condition);
        o["repetition"] = t.repetition;
        o["status"] = t.status;
        o["review"] = t.review_status;
        o["duration_s"] = t.duration_s;
        o["software_version"] = QString::fromStdString(c.software_version);
        QJsonObject conv, measures;
        for (const auto& [k, v] : c.conventions) conv[QString::fromStdString(k)] = QString::fromStdString(v);
        o["conventions"] = conv;
        std::map<std::string, std::optional<double>> key;
        for (const auto& m : c.measures) {
            QJsonObject mo;
            mo["unit"] = QString::fromStdString(m.unit);
            if (m.value) {
                mo["value"] = *m.value;
            } else {
                mo["value"] = QJsonValue();
                mo["reason"] = QString::fromStdString(m.reason.english());
            }
            measures[QString::fromStdString(m.id)] = mo;
            key[m.id] = m.value;
        }
        o["measures"] = measures;
        results.append(o);
        auto num = [&](const char* id) {
            const auto it = key.find(id);
            return it != key.end() && it->second ? QString::number(*it->second, 'g', 10) : QString();
        };
        QStringList row = {
            t.uuid,
            opt.anonymise ? patientPseudonym(study, t.patient_id) : QString::number(t.patient_id),
            age >= 0 ? QString::number(age) : QString(),
            p ? p->sex : QString(),
            p ? QString::number(p->height_cm) : QString(),
            p ? QString::number(p->mass_kg) : QString()};
        if (opt.anonymise)
            row << QString::number(days);
        else
            row << csvText(p ? p->mrn : QString()) << csvText(p ? p->name : QString()) << t.recorded_utc;
        row << csvText(t.protocol) << csvText(condition(t.condition)) << QString::number(t.repetition)
            << t.status << t.review_status << QString::number(t.duration_s, 'f', 3)
            << num("cop.ellipse_area_95") << num("cop.mean_velocity") << num("cop.mean_power_frequency")
            << num("cop.path_length") << num("com.equilibrium_score");
        summary += row.join(',') + '\n';
        if (opt.csv) {
            AnalysisOptions ao;
            try {
                ao.conventions = Conventions::fromDescription(c.conventions);
            } catch (const std::exception&) {
            }
            const TrialResult r = analyze(c.recording, ao);
            writeFileAtomically(
                (out + QStringLiteral("/trials/") + t.uuid + QStringLiteral(".csv")).toStdString(),
                trialCsv(c.recording, r));
        }
        ++sum.trials;
    }
    QJsonObject root;
    root["format"] = QStringLiteral("swaylab-export");
    root["software_version"] = QString::fromLatin1(softwareVersion());
    root["anonymised"] = opt.anonymise;
    root["trials"] = results;
    writeFileAtomically((out + QStringLiteral("/results.json")).toStdString(),
                        QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString());
    writeFileAtomically((out + QStringLiteral("/summary.csv")).toStdString(), summary.toStdString());
    if (progress) progress(done, rows.size());
    return sum;
}

}  // namespace swaylab
