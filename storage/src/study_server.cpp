// A study whose registry is on a PostgreSQL server: creating it (study init), moving an SQLite
// registry there (study migrate), what `study info` says, the roles and their rights.
#include "registry_sql.h"

#include <unistd.h>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QSqlRecord>
#include <QVariant>

namespace swaylab {

using registry::exec;
using registry::isServer;

namespace {
// The tables of the registry, in an order that keeps foreign keys satisfied while copying.
const char* const kTables[] = {"patients", "sessions", "trials", "audit_log", "pending_results"};
}  // namespace

void Study::setUpServerRoles() {
    // Run in the transaction that creates the schema. swaylab_examiner records and reviews (no
    // column of a soft delete: `deleted`, `deleted_utc`); swaylab_admin also deletes, restores and
    // migrates: it owns the tables. Both are group roles (NOLOGIN): examiners' login roles are
    // granted one of them by the clinic's database administrator.
    exec(connection_,
         QStringLiteral("DO $$ BEGIN"
                        " IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'swaylab_examiner') THEN"
                        " CREATE ROLE swaylab_examiner NOLOGIN; END IF;"
                        " IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'swaylab_admin') THEN"
                        " CREATE ROLE swaylab_admin NOLOGIN; END IF; END $$"));
    exec(connection_, QStringLiteral("GRANT swaylab_examiner TO swaylab_admin"));
    exec(connection_, QStringLiteral("GRANT swaylab_admin TO CURRENT_USER"));
    for (const char* t : kTables)
        exec(connection_, QStringLiteral("ALTER TABLE %1 OWNER TO swaylab_admin").arg(QLatin1String(t)));
    for (const char* t : {"registry_meta", "work_queue", "work_job"})
        exec(connection_, QStringLiteral("ALTER TABLE %1 OWNER TO swaylab_admin").arg(QLatin1String(t)));
    // A re-analysis spread over workstations: its queue and its conventions.
    exec(connection_,
         QStringLiteral("GRANT SELECT, INSERT, UPDATE, DELETE ON work_queue, work_job TO swaylab_examiner"));
    exec(connection_, QStringLiteral("GRANT USAGE ON SCHEMA public TO swaylab_examiner"));
    exec(connection_, QStringLiteral("GRANT SELECT ON ALL TABLES IN SCHEMA public TO swaylab_examiner"));
    exec(connection_, QStringLiteral("GRANT USAGE ON ALL SEQUENCES IN SCHEMA public TO swaylab_examiner"));
    exec(connection_,
         QStringLiteral("GRANT INSERT ON patients, sessions, trials, audit_log, pending_results TO "
                        "swaylab_examiner"));
    exec(connection_, QStringLiteral("GRANT DELETE ON pending_results TO swaylab_examiner"));
    exec(connection_, QStringLiteral("GRANT UPDATE (mrn, name, birth_date, sex, height_cm, mass_kg, notes,"
                                     " dominant_side) ON patients TO swaylab_examiner"));
    exec(
        connection_,
        QStringLiteral("GRANT UPDATE (patient_id, protocol, condition, repetition, status, device, "
                       "recorded_utc, duration_s, samples, summary_json, review_status, review_reason, notes)"
                       " ON trials TO swaylab_examiner"));
}

QString Study::role() const {
    if (!server_) return {};
    auto q = exec(connection_, QStringLiteral("SELECT CURRENT_USER"));
    return q.next() ? q.value(0).toString() : QString();
}

bool Study::canDelete() const {
    if (!isServer(connection_)) return true;
    auto q = exec(connection_, QStringLiteral("SELECT has_column_privilege('patients', 'deleted', 'UPDATE')"
                                              " AND has_column_privilege('trials', 'deleted', 'UPDATE')"));
    return q.next() && q.value(0).toBool();
}

RegistryInfo Study::info() const {
    RegistryInfo r;
    r.engine = server_ ? QStringLiteral("postgresql") : QStringLiteral("sqlite");
    r.location = registryDescription();
    if (server_) r.url = server_->url();
    r.schema_version = schemaVersion();
    auto count = [&](const char* t) {
        auto q = exec(connection_, QStringLiteral("SELECT COUNT(*) FROM %1").arg(QLatin1String(t)));
        return q.next() ? q.value(0).toLongLong() : 0;
    };
    r.patients = count("patients");
    r.trials = count("trials");
    r.audit_entries = count("audit_log");
    QStringList seen;
    for (auto q = exec(connection_, QStringLiteral("SELECT DISTINCT workstation FROM audit_log WHERE "
                                                   "workstation IS NOT NULL AND workstation <> ''"));
         q.next();)
        seen << q.value(0).toString();
    for (const QString& d : QDir(dir_ + "/journal").entryList(QDir::Dirs | QDir::NoDotAndDotDot)) seen << d;
    seen.removeDuplicates();
    seen.sort();
    r.workstations = seen;
    r.role = role();
    r.can_delete = canDelete();
    return r;
}

namespace {
void refuseExistingRegistry(const QString& dir, const char* command) {
    if (const auto s = readRegistryConf(dir))
        throw StorageError(
            (dir + ": the study's registry is already on " + s->describe() + " (registry.conf)")
                .toStdString());
    if (QFile::exists(QDir(dir).filePath(QStringLiteral("study.sqlite"))) &&
        QLatin1String(command) == QLatin1String("init"))
        throw StorageError((dir +
                            ": the study has an SQLite registry (study.sqlite): `swaylab-cli study "
                            "migrate --study " +
                            dir + " --to postgresql://…` moves it to a server")
                               .toStdString());
}

// Refuses a server database that already holds a SwayLab registry (or cannot be reached), before
// anything is written.
void requireEmptyDatabase(const RegistryServer& server) {
    const QString conn = QStringLiteral("swaylab-probe-%1").arg(::getpid());
    QString why;
    bool taken = false;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), conn);
        db.setHostName(server.host);
        db.setPort(server.port);
        db.setDatabaseName(server.database);
        const QString role =
            qEnvironmentVariableIsSet("PGUSER") ? qEnvironmentVariable("PGUSER") : server.user;
        if (!role.isEmpty()) db.setUserName(role);
        db.setConnectOptions(QStringLiteral("sslmode=%1;connect_timeout=10").arg(server.sslmode));
        if (db.open()) {
            QSqlQuery q(db);
            taken = q.exec(QStringLiteral("SELECT to_regclass('patients') IS NOT NULL")) && q.next() &&
                    q.value(0).toBool();
        } else {
            why = db.lastError().text().simplified();
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(conn);
    if (!why.isEmpty())
        throw ServerUnreachableError((server.describe() + ": cannot connect (" + why + ")").toStdString());
    if (taken)
        throw StorageError((server.describe() +
                            ": the database already holds a SwayLab registry (a table patients); each study "
                            "needs a database of its own")
                               .toStdString());
}
}  // namespace

void Study::initOnServer(const QString& dirIn, const RegistryServer& server) {
    const QString dir = QDir(dirIn).absolutePath();
    refuseExistingRegistry(dir, "init");
    if (!QDir().mkpath(dir)) throw StorageError((dir + ": cannot create the folder").toStdString());
    requireEmptyDatabase(server);
    // registry.conf first: the Study that opens it creates the schema and the roles in one
    // transaction. When that fails, registry.conf goes again and the folder is as it was.
    writeRegistryConf(dir, server);
    try {
        Study s(dir);
        s.audit(QStringLiteral("init"), QStringLiteral("registry"), server.database, server.url());
    } catch (...) {
        QFile::remove(QDir(dir).filePath(QStringLiteral("registry.conf")));
        throw;
    }
}

std::vector<std::pair<QString, qint64>> Study::migrateToServer(const QString& dirIn,
                                                               const RegistryServer& server) {
    const QString dir = QDir(dirIn).absolutePath();
    refuseExistingRegistry(dir, "migrate");
    const QString dbPath = QDir(dir).filePath(QStringLiteral("study.sqlite"));
    if (!QFile::exists(dbPath))
        throw StorageError((dir + ": no SQLite registry (study.sqlite) to migrate; `study init` makes a new "
                                  "study on a server")
                               .toStdString());
    const QString stage = dir + "/.registry-migrate-" + QString::number(::getpid());
    requireEmptyDatabase(server);
    std::vector<std::pair<QString, qint64>> counts;
    {
        Study src(dir);  // recovers this workstation's journals first
        const BatchLock lock(src, QStringLiteral("a migration to ") + server.describe());
        // No other process writes the SQLite registry while it is copied (BEGIN IMMEDIATE holds its
        // write lock); stop the other workstations before migrating.
        exec(src.connection_, QStringLiteral("BEGIN IMMEDIATE"));
        struct Release {
            QString conn;
            ~Release() { QSqlQuery(QSqlDatabase::database(conn, false)).exec(QStringLiteral("ROLLBACK")); }
        } release{src.connection_};
        try {
            if (!QDir().mkpath(stage))
                throw StorageError((stage + ": cannot create the folder").toStdString());
            writeRegistryConf(stage, server);
            Study dst(stage);  // creates the schema and the roles on the server
            registry::write(dst.connection_, [&] {
                counts.clear();
                for (const char* t : kTables) {
                    const QString table = QLatin1String(t);
                    auto rows = exec(src.connection_, "SELECT * FROM " + table);
                    const QSqlRecord rec = rows.record();
                    QStringList cols, marks;
                    for (int i = 0; i < rec.count(); ++i)
                        cols << rec.fieldName(i), marks << QStringLiteral("?");
                    const QString insert = QStringLiteral("INSERT INTO %1 (%2) VALUES (%3)")
                                               .arg(table, cols.join(", "), marks.join(", "));
                    qint64 n = 0;
                    while (rows.next()) {
                        QVariantList args;
                        for (int i = 0; i < rec.count(); ++i) args << rows.value(i);
                        exec(dst.connection_, insert, args);
                        ++n;
                    }
                    counts.emplace_back(table, n);
                }
                for (const char* t : {"patients", "sessions", "audit_log"})
                    exec(dst.connection_,
                         QStringLiteral("SELECT setval(pg_get_serial_sequence('%1', 'id'), GREATEST((SELECT "
                                        "MAX(id) FROM %1), 1))")
                             .arg(QLatin1String(t)));
                // The counts, on both sides, before anything is switched.
                for (const auto& [table, n] : counts) {
                    auto a = exec(src.connection_, "SELECT COUNT(*) FROM " + table);
                    auto b = exec(dst.connection_, "SELECT COUNT(*) FROM " + table);
                    const qint64 na = a.next() ? a.value(0).toLongLong() : -1;
                    const qint64 nb = b.next() ? b.value(0).toLongLong() : -2;
                    if (na != n || nb != n)
                        throw StorageError(
                            QStringLiteral("%1: %2 has %3 rows in study.sqlite and %4 on the server "
                                           "after copying %5; nothing was switched")
                                .arg(dir, table)
                                .arg(na)
                                .arg(nb)
                                .arg(n)
                                .toStdString());
                }
                QStringList said;
                for (const auto& [table, n] : counts) said << QStringLiteral("%1 %2").arg(n).arg(table);
                dst.audit(QStringLiteral("migrate"), QStringLiteral("registry"), server.database,
                          "from " + dbPath + " (" + said.join(", ") + ")");
            });
        } catch (...) {
            QDir(stage).removeRecursively();
            throw;
        }
    }
    QDir(stage).removeRecursively();
    // registry.conf before the file is moved: a kill in between leaves a study on the server (which
    // has everything) beside its old file, never one without a registry.
    writeRegistryConf(dir, server);
    const QString aside = dbPath + QStringLiteral(".migrated-") +
                          QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddTHHmmssZ"));
    for (const char* suffix : {"", "-wal", "-shm"}) {
        const QString from = dbPath + QLatin1String(suffix), to = aside + QLatin1String(suffix);
        if (QFile::exists(from) && !QFile::rename(from, to))
            throw StorageError((from + ": copied to the server and switched over, but cannot be renamed to " +
                                to + "; rename it by hand")
                                   .toStdString());
    }
    return counts;
}

std::size_t Study::registerWaitingTrials() {
    journalProblems_.clear();
    recoverJournals();
    std::size_t waiting = 0;  // not counting a journal being recorded now
    for (const QString& folder : journalFolders())
        for (const QString& f : QDir(folder).entryList({QStringLiteral("*.part")}, QDir::Files))
            if (const int fd = registry::lockJournalIfFree(folder + "/" + f); fd >= 0) {
                ::close(fd);
                ++waiting;
            }
    return waiting;
}

}  // namespace swaylab
