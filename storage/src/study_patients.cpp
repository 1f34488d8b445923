// The study's patients: adding, editing, deleting and restoring them, with unique MRNs.
#include "registry_sql.h"

#include <QSqlQuery>
#include <QVariant>

namespace swaylab {

using registry::exec;
using registry::isServer;

void Study::checkMrnFree(const QString& mrn, qint64 self) const {
    if (mrn.trimmed().isEmpty()) return;
    auto q = exec(connection_,
                  QStringLiteral("SELECT id, name FROM patients WHERE mrn = ? AND deleted = 0 AND id <> ?"),
                  {mrn.trimmed(), self});
    if (q.next())
        throw StorageError(("MRN " + mrn.trimmed() + " already belongs to " + q.value(1).toString() +
                            " (id " + q.value(0).toString() + ")")
                               .toStdString());
}

namespace {
// The database's own check of unique live MRNs (the index patients_mrn_live), said as the
// application's check says it: the other workstation's insert won.
template <class F>
auto mrnChecked(const QString& mrn, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const StorageError& e) {
        const std::string what = e.what();
        if (what.find("patients_mrn_live") != std::string::npos ||
            what.find("UNIQUE constraint failed: patients.mrn") != std::string::npos)
            throw StorageError("MRN " + mrn.trimmed().toStdString() +
                               " already belongs to another patient (stored a moment ago, perhaps on "
                               "another workstation)");
        throw;
    }
}

// Every path that stores a patient (the GUI, every CLI command, a rebuild) checks the same: a name,
// text fields without control characters (a tab or newline broke `patients list`), a real birth date
// that is not in the future and gives an age of at most 120, plausible height and mass.
void validatePatient(const Patient& p) {
    if (p.name.trimmed().isEmpty()) throw StorageError("patient: a name is required");
    for (const auto& [field, text] : {std::pair{"name", p.name}, std::pair{"MRN", p.mrn}})
        for (const QChar c : text)
            if (c.category() == QChar::Other_Control)
                throw StorageError(
                    std::string("patient: the ") + field +
                    " holds a control character (a tab or a line break?); type it on one line");
    if (p.name.size() > 200 || p.mrn.size() > 64)
        throw StorageError("patient: the name (200) or the MRN (64 characters) is too long");
    if (!p.birth_date.isEmpty()) {
        const QDate b = QDate::fromString(p.birth_date, QStringLiteral("yyyy-MM-dd"));
        const QDate today = QDate::currentDate();
        if (!b.isValid())
            throw StorageError("patient: birth date '" + p.birth_date.left(40).toStdString() +
                               "' is not a date (YYYY-MM-DD expected, e.g. 1961-04-23)");
        if (b > today)
            throw StorageError("patient: birth date " + p.birth_date.toStdString() + " is in the future");
        if (b < today.addYears(-120))
            throw StorageError("patient: birth date " + p.birth_date.toStdString() +
                               " gives an age over 120 years");
    }
    if (!p.sex.isEmpty() && p.sex != "F" && p.sex != "M" && p.sex != "X")
        throw StorageError("patient: sex must be F, M or X");
    if (!(p.height_cm >= 50 && p.height_cm <= 250)) throw StorageError("patient: height must be 50–250 cm");
    if (!(p.mass_kg >= 10 && p.mass_kg <= 300)) throw StorageError("patient: mass must be 10–300 kg");
}
}  // namespace

qint64 Study::addPatient(const Patient& p) {
    validatePatient(p);
    // The check and the insert in one serializable transaction; the database's unique index on live
    // MRNs stops two workstations that add the same MRN at the same moment.
    return mrnChecked(p.mrn, [&] {
        return registry::write(connection_, [&] {
            checkMrnFree(p.mrn, 0);
            const bool pg = isServer(connection_);
            auto q = exec(
                connection_,
                QStringLiteral("INSERT INTO patients (mrn, name, birth_date, sex, height_cm, mass_kg,"
                               " notes, dominant_side, created_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)") +
                    (pg ? QStringLiteral(" RETURNING id") : QString()),
                {p.mrn, p.name.trimmed(), p.birth_date, p.sex, p.height_cm, p.mass_kg, p.notes,
                 p.dominant_side, QDateTime::currentDateTimeUtc().toString(Qt::ISODate)});
            const qint64 id = pg ? (q.next() ? q.value(0).toLongLong() : 0) : q.lastInsertId().toLongLong();
            audit(QStringLiteral("create"), QStringLiteral("patients"), QString::number(id),
                  QStringLiteral("height_cm=%1 mass_kg=%2").arg(p.height_cm).arg(p.mass_kg));
            return id;
        });
    });
}

std::vector<Patient> Study::listPatients(const QString& search) const {
    QString like = search.trimmed();
    // A prefix of the name (any case) or of the MRN; on a server through lower(name)'s index.
    const bool pg = isServer(connection_);
    if (pg)
        like.replace('\\', QLatin1String("\\\\"))
            .replace('%', QLatin1String("\\%"))
            .replace('_', QLatin1String("\\_"));
    like += '%';
    const QString order = pg ? QStringLiteral(" ORDER BY lower(p.name), p.id")
                             : QStringLiteral(" ORDER BY p.name COLLATE NOCASE");
    if (search.trimmed().isEmpty()) return selectPatients(QStringLiteral("p.deleted = 0") + order);
    return selectPatients(
        (pg ? QStringLiteral("p.deleted = 0 AND (lower(p.name) LIKE lower(?) OR p.mrn LIKE ?)")
            : QStringLiteral("p.deleted = 0 AND (p.name LIKE ? OR p.mrn LIKE ?)")) +
            order,
        {like, like});
}

std::vector<Patient> Study::selectPatients(const QString& where, const QVariantList& args) const {
    auto q = exec(
        connection_,
        QStringLiteral("SELECT p.id, p.mrn, p.name, p.birth_date, p.sex, p.height_cm, p.mass_kg, p.notes,"
                       " p.dominant_side, (SELECT MAX(recorded_utc) FROM trials t WHERE t.patient_id = p.id"
                       " AND t.deleted = 0) FROM patients p WHERE ") +
            where,
        args);
    std::vector<Patient> out;
    while (q.next()) {
        Patient p;
        p.id = q.value(0).toLongLong();
        p.mrn = q.value(1).toString();
        p.name = q.value(2).toString();
        p.birth_date = q.value(3).toString();
        p.sex = q.value(4).toString();
        p.height_cm = q.value(5).toDouble();
        p.mass_kg = q.value(6).toDouble();
        p.notes = q.value(7).toString();
        p.dominant_side = q.value(8).toString();
        p.last_visit = q.value(9).toString();
        out.push_back(p);
    }
    return out;
}

void Study::editPatient(qint64 id, const Patient& p) {
    const auto old = patient(id);
    if (!old) throw StorageError("patient " + std::to_string(id) + ": no such patient");
    validatePatient(p);
    // What changed, field by field, for the audit log.
    QStringList changes;
    auto cmp = [&](const char* field, const QString& a, const QString& b) {
        if (a != b) changes << QStringLiteral("%1: %2 → %3").arg(QLatin1String(field), a, b);
    };
    cmp("mrn", old->mrn, p.mrn);
    cmp("name", old->name, p.name.trimmed());
    cmp("birth_date", old->birth_date, p.birth_date);
    cmp("sex", old->sex, p.sex);
    cmp("height_cm", QString::number(old->height_cm), QString::number(p.height_cm));
    cmp("mass_kg", QString::number(old->mass_kg), QString::number(p.mass_kg));
    cmp("notes", old->notes, p.notes);
    cmp("dominant_side", old->dominant_side, p.dominant_side);
    if (changes.isEmpty()) return;
    mrnChecked(p.mrn, [&] {
        registry::write(connection_, [&] {
            checkMrnFree(p.mrn, id);
            exec(connection_,
                 QStringLiteral("UPDATE patients SET mrn = ?, name = ?, birth_date = ?, sex = ?, height_cm = "
                                "?, mass_kg = ?,"
                                " notes = ?, dominant_side = ? WHERE id = ?"),
                 {p.mrn, p.name.trimmed(), p.birth_date, p.sex, p.height_cm, p.mass_kg, p.notes,
                  p.dominant_side, id});
            audit(QStringLiteral("edit"), QStringLiteral("patients"), QString::number(id),
                  changes.join("; "));
        });
        return 0;
    });
}

void Study::setDeleted(const QString& table, const QString& keyColumn, const QVariant& key, bool deleted) {
    registry::write(connection_, [&] {
        auto q = exec(
            connection_,
            QStringLiteral("UPDATE %1 SET deleted = ?, deleted_utc = ? WHERE %2 = ?").arg(table, keyColumn),
            {deleted ? 1 : 0, deleted ? QDateTime::currentDateTimeUtc().toString(Qt::ISODate) : QString(),
             key});
        if (q.numRowsAffected() != 1)
            throw StorageError((table + " " + key.toString() + ": no such row").toStdString());
        audit(deleted ? QStringLiteral("delete") : QStringLiteral("restore"), table, key.toString(), {});
    });
}

void Study::deletePatient(qint64 id) {
    setDeleted(QStringLiteral("patients"), QStringLiteral("id"), id, true);
}
void Study::restorePatient(qint64 id) {
    {
        auto q = exec(connection_, QStringLiteral("SELECT mrn FROM patients WHERE id = ?"), {id});
        if (q.next()) checkMrnFree(q.value(0).toString(), id);
    }
    setDeleted(QStringLiteral("patients"), QStringLiteral("id"), id, false);
}
void Study::deleteTrial(const QString& uuid) {
    setDeleted(QStringLiteral("trials"), QStringLiteral("uuid"), uuid, true);
}
void Study::restoreTrial(const QString& uuid) {
    setDeleted(QStringLiteral("trials"), QStringLiteral("uuid"), uuid, false);
}

void Study::setTrialCondition(const QString& uuid, const QString& condition) {
    const auto old = trial(uuid);
    if (!old) throw StorageError("trial " + uuid.toStdString() + ": no such trial");
    if (old->condition == condition) return;
    // The file first (it alone is enough to rebuild the row), with its results as stored.
    const std::string path = trialPath(uuid).toStdString();
    TrialFileContents c = readTrialFile(path, true, TrialSource::OwnStudy);
    c.info.condition = condition.toStdString();
    c.recording.condition = c.info.condition;
    AnalysisOptions ao;
    ao.conventions = Conventions::fromDescription(c.conventions);
    rewriteTrialResults(path, c.recording, c.info, analyze(c.recording, ao));
    registry::write(connection_, [&] {
        exec(connection_, QStringLiteral("UPDATE trials SET condition = ? WHERE uuid = ?"),
             {condition, uuid});
        audit(QStringLiteral("edit"), QStringLiteral("trials"), uuid,
              QStringLiteral("condition: %1 → %2").arg(old->condition, condition));
    });
}

std::vector<Patient> Study::deletedPatients() const {
    auto q =
        exec(connection_, QStringLiteral("SELECT id, name FROM patients WHERE deleted = 1 ORDER BY name"));
    std::vector<Patient> out;
    while (q.next()) {
        Patient p;
        p.id = q.value(0).toLongLong();
        p.name = q.value(1).toString();
        out.push_back(p);
    }
    return out;
}

std::optional<Patient> Study::patient(qint64 id) const {
    auto rows = selectPatients(QStringLiteral("p.deleted = 0 AND p.id = ?"), {id});
    if (rows.empty()) return std::nullopt;
    return rows.front();
}

}  // namespace swaylab
