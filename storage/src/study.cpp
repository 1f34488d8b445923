#include "swaylab/storage/study.h"
#include <unistd.h>

#include "registry_sql.h"
#include "swaylab/devices/device_registry.h"
#include "swaylab/storage/atomic_file.h"
#include "swaylab/storage/journal.h"
#include "swaylab/storage/registry.h"
#include "swaylab/storage/work_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QUuid>
#include <QVariant>
#include <QtConcurrent/QtConcurrentMap>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

namespace swaylab {

using registry::exec;
using registry::isServer;

namespace {

std::atomic<int> connectionCounter{0};

QString osUser() {
    const QByteArray u = qgetenv("USER");
    return u.isEmpty() ? QStringLiteral("unknown") : QString::fromLocal8Bit(u);
}

}  // namespace

QString newUuid() {
    return QUuid::createUuid().toString(QUuid::WithoutBraces);
}

Study::Study(const QString& dir, const QString& user, const SignIn& signIn)
    : dir_(QDir(dir).absolutePath()), user_(user.isEmpty() ? osUser() : user), workstation_(workstationId()) {
    server_ = readRegistryConf(dir_);
    QDir d;
    for (const QString& sub : {QString(), QStringLiteral("trials"), QStringLiteral("journal"),
                               QStringLiteral("journal/") + workstation_}) {
        const QString p = sub.isEmpty() ? dir_ : dir_ + "/" + sub;
        if (!d.exists(p)) {
            if (!d.mkpath(p))
                throw StorageError(
                    (p + ": cannot create the folder (read-only or no permission?)").toStdString());
            ::chmod(p.toLocal8Bit().constData(), 0700);
        }
    }
    // A study SwayLab cannot write is refused at once, with the reason, before anything is touched
    // (::access uses the effective user, as the writes would).
    for (const QString& p : {dir_, dir_ + QStringLiteral("/trials"), dir_ + QStringLiteral("/journal"),
                             dir_ + QStringLiteral("/study.sqlite")})
        if (QFile::exists(p) && ::access(p.toLocal8Bit().constData(), W_OK) != 0)
            throw StorageError(
                (p + ": the study is read-only for " + user_ +
                 " (no write permission): SwayLab writes its registry, journal and trial files "
                 "there; copy the study to a writable folder or fix its permissions")
                    .toStdString());
    removeStaleTemporaries();
    connection_ = QStringLiteral("swaylab-study-%1").arg(connectionCounter.fetch_add(1));
    if (server_) {
        openServer(signIn);
    } else {
        openSqlite();
    }
    recoverJournals();
    resyncPendingResults();
}

void Study::openServer(const SignIn& signIn) {
    const QString where = server_->describe();
    registry::setDescription(connection_, where);
    QString failure;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection_);
        if (!db.isValid())
            throw StorageError(
                (where + ": Qt's PostgreSQL driver (QPSQL, Debian package libqt6sql6-psql) is not available")
                    .toStdString());
        db.setHostName(server_->host);
        db.setPort(server_->port);
        db.setDatabaseName(server_->database);
        // The role: the sign-in's, else PGUSER, else registry.conf's default; the password from
        // the sign-in, else libpq's own means (~/.pgpass, PGPASSFILE, a service file).
        const QString role = !signIn.role.isEmpty()                ? signIn.role
                             : qEnvironmentVariableIsSet("PGUSER") ? qEnvironmentVariable("PGUSER")
                                                                   : server_->user;
        if (!role.isEmpty()) db.setUserName(role);
        if (!signIn.password.isEmpty()) db.setPassword(signIn.password);
        // The session: no notices on stderr; no JIT (it cost 0.3 s of a 0.6-s patient list, short
        // queries gain nothing from it); sorts of a clinic's patient list in memory (32 MB). A slow
        // or unreachable server is an error, not a hang: no statement runs over 30 s (the longest,
        // queuing a million trials for a re-analysis, takes ~2 s), and TCP keepalives find a
        // server gone from the network within about 25 s.
        db.setConnectOptions(
            QStringLiteral(
                "sslmode=%1;connect_timeout=10;keepalives=1;keepalives_idle=10;keepalives_interval=5;"
                "keepalives_count=3;application_name='swaylab %2 %3';options='-c "
                "client_min_messages=warning -c jit=off -c work_mem=32MB -c statement_timeout=30000'")
                .arg(server_->sslmode, workstation_)
                .arg(::getpid()));
        if (!db.open())
            failure = "as " + (role.isEmpty() ? osUser() : role) + ": " + db.lastError().text().simplified();
    }
    if (!failure.isEmpty()) {
        QSqlDatabase::removeDatabase(connection_);
        registry::setDescription(connection_, {});
        throw ServerUnreachableError((where + ": cannot connect (" + failure + ")").toStdString());
    }
    try {
        migrate();
    } catch (...) {
        QSqlDatabase::removeDatabase(connection_);
        registry::setDescription(connection_, {});
        throw;
    }
}

void Study::openSqlite() {
    const QString dbPath = dir_ + "/study.sqlite";
    // A registry that is empty beside trial files, or not a database at all, is never taken for a
    // new study (every patient would silently disappear): refused, naming it and the way out.
    const QString advice =
        QStringLiteral(
            "; nothing was changed. `swaylab-cli batch --study %1 --rebuild-index` sets it aside and "
            "rebuilds the registry from the trial files")
            .arg(dir_);
    if (const QString problem = registryProblem(dir_); !problem.isEmpty())
        throw DamagedRegistryError((dbPath + ": " + problem + advice).toStdString());
    registry::setDescription(connection_, dbPath);
    const bool fresh = !QFile::exists(dbPath);
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connection_);
        if (!db.isValid()) throw StorageError("the Qt SQLite driver (QSQLITE) is not available");
        db.setDatabaseName(dbPath);
        db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=10000"));
        if (!db.open())
            throw StorageError((dbPath + ": cannot open: " + db.lastError().text()).toStdString());
    }
    if (fresh) ::chmod(dbPath.toLocal8Bit().constData(), 0600);
    try {
        exec(connection_, QStringLiteral("PRAGMA foreign_keys = ON"));
        exec(connection_, QStringLiteral("PRAGMA journal_mode = WAL"));
        migrate();
    } catch (const StorageError& e) {  // damaged past its header: said with its path
        QSqlDatabase::removeDatabase(connection_);
        registry::setDescription(connection_, {});
        throw DamagedRegistryError(
            (dbPath + ": the registry cannot be read (" + QString::fromStdString(e.what()) + ")" + advice)
                .toStdString());
    }
}

void Study::removeStaleTemporaries() {
    // A writer killed mid-write leaves ".<name>.tmp-<pid>" (atomic_file): removed once that
    // process is gone (a live one is still writing it).
    static const QRegularExpression tmp(QStringLiteral("^\\..+\\.tmp-([0-9]+)$"));
    for (const QString& sub : {QStringLiteral("trials"), QString()}) {
        QDir d(sub.isEmpty() ? dir_ : dir_ + "/" + sub);
        for (const QString& f : d.entryList(QDir::Files | QDir::Hidden)) {
            const auto m = tmp.match(f);
            if (!m.hasMatch()) continue;
            const pid_t pid = static_cast<pid_t>(m.captured(1).toLongLong());
            if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) QFile::remove(d.filePath(f));
        }
    }
}

QString Study::registryProblem(const QString& dir) {
    const QFileInfo db(QDir(dir).filePath(QStringLiteral("study.sqlite")));
    if (!db.exists()) return {};
    if (db.size() == 0) {
        const auto trials = QDir(QDir(dir).filePath(QStringLiteral("trials")))
                                .entryList({QStringLiteral("*.h5")}, QDir::Files);
        return trials.isEmpty()
                   ? QString()
                   : QStringLiteral("the registry is empty (0 bytes) while trials/ holds %1 trial file(s)")
                         .arg(trials.size());
    }
    QFile f(db.filePath());
    if (!f.open(QIODevice::ReadOnly)) return {};  // said by the open that follows
    static const QByteArray header("SQLite format 3\0", 16);
    if (f.read(16) != header) return QStringLiteral("the registry is not an SQLite database (damaged)");
    return {};
}

QString Study::setRegistryAside(const QString& dir) {
    const QString db = QDir(dir).filePath(QStringLiteral("study.sqlite"));
    if (!QFile::exists(db)) return {};
    const QString aside = db + QStringLiteral(".damaged-") +
                          QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddTHHmmssZ"));
    for (const char* suffix : {"", "-wal", "-shm"}) {
        const QString from = db + QLatin1String(suffix), to = aside + QLatin1String(suffix);
        if (QFile::exists(from) && !QFile::rename(from, to))
            throw StorageError((from + ": cannot move the damaged registry aside to " + to).toStdString());
    }
    return aside;
}

QString Study::journalPath(const QString& uuid) const {
    if (!isTrialUuid(uuid)) throw StorageError("'" + uuid.left(60).toStdString() + "' is not a trial uuid");
    return dir_ + "/journal/" + workstation_ + "/" + uuid + ".part";
}

std::map<std::string, DeviceSettings> Study::deviceSettings() const {
    std::map<std::string, DeviceSettings> out;
    const QString path = dir_ + "/devices.json";
    QFile f(path);
    if (!f.exists()) return out;
    if (!f.open(QIODevice::ReadOnly))
        throw StorageError(path.toStdString() +
                           ": cannot read the device settings: " + f.errorString().toStdString());
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject())
        throw StorageError(path.toStdString() + ": not a JSON object of device settings (at byte " +
                           std::to_string(err.offset) + ": " + err.errorString().toStdString() + ")");
    const QJsonObject root = doc.object();
    for (auto it = root.begin(); it != root.end(); ++it) {
        if (!deviceKindOf(it.key().toStdString()))
            throw StorageError(path.toStdString() + ": '" + it.key().toStdString() +
                               "' is no kind of device (" + deviceSpecForms() + ")");
        try {
            out[it.key().toStdString()] = deviceSettingsFromJson(it.value().toObject());
        } catch (const std::invalid_argument& e) {
            throw StorageError(path.toStdString() + ": " + it.key().toStdString() + "." + e.what());
        }
    }
    return out;
}

void Study::setDeviceSettings(const std::string& kind, const DeviceSettings& s) {
    if (!deviceKindOf(kind))
        throw StorageError("'" + kind + "' is no kind of device (" + deviceSpecForms() + ")");
    auto all = deviceSettings();
    if (s.empty())
        all.erase(kind);
    else
        all[kind] = s;
    QJsonObject root;
    for (const auto& [k, v] : all) root[QString::fromStdString(k)] = toJson(v);
    writeFileAtomically((dir_ + "/devices.json").toStdString(),
                        QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString());
}

BatchLock::BatchLock(const QString& studyDir, const QString& what) {
    const QString path = QDir(studyDir).filePath(QStringLiteral(".batch.lock"));
    fd_ = ::open(QFile::encodeName(path).constData(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd_ < 0)
        throw StorageError((path + ": cannot open the batch lock: " + qt_error_string(errno)).toStdString());
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        char who[256] = {};
        const ssize_t n = ::pread(fd_, who, sizeof who - 1, 0);
        ::close(fd_);
        fd_ = -1;
        throw StorageError(
            (QDir(studyDir).absolutePath() + ": another batch operation is running on this study (" +
             (n > 0 ? QString::fromUtf8(who, static_cast<int>(n)).trimmed() : QStringLiteral("unknown")) +
             "); wait for it to finish, then try again")
                .toStdString());
    }
    const QByteArray me = (what + QStringLiteral(" by process %1 since %2\n")
                                      .arg(::getpid())
                                      .arg(QDateTime::currentDateTimeUtc().toString(Qt::ISODate)))
                              .toUtf8();
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.constData(), static_cast<size_t>(me.size()), 0) < 0) {
        // who holds it is only informative: the flock is the lock
    }
}

namespace {
// The batch lock's key on a server (one database per study): "SWLB".
constexpr qint64 kBatchLockKey = 0x53574C42;
}  // namespace

BatchLock::BatchLock(const Study& study, const QString& what, bool shared) {
    if (!isServer(study.connection_)) {
        *this = BatchLock(study.dir(), what);
        return;
    }
    // A session-level advisory lock on a connection of its own: held while this lives, released by
    // the server when the process dies (its connection drops). flock is unreliable on NFS/SMB.
    connection_ = study.connection_ + QStringLiteral("-batch-lock");
    const QString where = study.registryDescription();
    {
        QSqlDatabase db = QSqlDatabase::cloneDatabase(study.connection_, connection_);
        if (!db.open()) {
            const QString why = db.lastError().text().simplified();
            QSqlDatabase::removeDatabase(connection_);
            connection_.clear();
            throw StorageError((where + ": cannot connect for the batch lock (" + why + ")").toStdString());
        }
    }
    registry::setDescription(connection_, where);
    try {
        auto q = exec(connection_,
                      shared ? QStringLiteral("SELECT pg_try_advisory_lock_shared(?)")
                             : QStringLiteral("SELECT pg_try_advisory_lock(?)"),
                      {kBatchLockKey});
        if (q.next() && q.value(0).toBool()) return;
        QString who = QStringLiteral("unknown");
        auto h = exec(connection_,
                      QStringLiteral("SELECT a.application_name, a.backend_start FROM pg_locks l JOIN "
                                     "pg_stat_activity a ON a.pid = l.pid WHERE l.locktype = 'advisory' AND "
                                     "l.granted AND l.objid = ?"),
                      {kBatchLockKey});
        if (h.next())
            who = h.value(0).toString() + QStringLiteral(" (process and workstation) since ") +
                  h.value(1).toDateTime().toUTC().toString(Qt::ISODate);
        throw StorageError((study.dir() + ": another batch operation is running on this study (" + who +
                            ", lock held in " + where + "); wait for it to finish, then try again")
                               .toStdString());
    } catch (...) {
        release();
        throw;
    }
}

BatchLock::BatchLock(BatchLock&& o) noexcept : fd_(o.fd_), connection_(std::move(o.connection_)) {
    o.fd_ = -1;
    o.connection_.clear();
}

BatchLock& BatchLock::operator=(BatchLock&& o) noexcept {
    if (this != &o) {
        release();
        fd_ = o.fd_;
        connection_ = std::move(o.connection_);
        o.fd_ = -1;
        o.connection_.clear();
    }
    return *this;
}

void BatchLock::release() {
    if (fd_ >= 0) ::close(fd_);  // releases the flock
    fd_ = -1;
    if (!connection_.isEmpty()) {
        {
            QSqlDatabase db = QSqlDatabase::database(connection_, false);
            db.close();  // ends the session: the server releases its advisory lock
        }
        QSqlDatabase::removeDatabase(connection_);
        registry::setDescription(connection_, {});
        connection_.clear();
    }
}

BatchLock::~BatchLock() {
    release();
}

qint64 Study::dataVersion() const {
    // On a server, the change counter is the audit log's newest entry: every change writes one.
    auto q =
        exec(connection_, isServer(connection_) ? QStringLiteral("SELECT COALESCE(MAX(id), 0) FROM audit_log")
                                                : QStringLiteral("PRAGMA data_version"));
    return q.next() ? q.value(0).toLongLong() : -1;
}

QString Study::integrityCheck() const {
    if (isServer(connection_)) {  // the server keeps its own files sound; every table must answer
        for (const char* t : {"patients", "sessions", "trials", "audit_log", "pending_results"})
            exec(connection_, QStringLiteral("SELECT 1 FROM %1 LIMIT 1").arg(QLatin1String(t)));
        return QStringLiteral("ok");
    }
    auto q = exec(connection_, QStringLiteral("PRAGMA integrity_check"));
    return q.next() ? q.value(0).toString() : QStringLiteral("no answer");
}

QStringList Study::journalFolders() const {
    return {dir_ + "/journal/" + workstation_, dir_ + "/journal"};
}

QString Study::registryDescription() const {
    return registry::description(connection_);
}

int registry::lockJournalIfFree(const QString& path) {
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

void Study::recoverJournals() {
    // This workstation's journals (journal/<workstation>/), and those of a study written before
    // journals had a folder per workstation (journal/ itself): never another workstation's, which
    // may be recording now on a file system where flock does not reach across machines.
    for (const QString& folder : journalFolders()) {
        QDir jd(folder);
        // A journal whose lock is held is being recorded right now (record in another process, or in
        // this one): it is left alone. Our lock, held while recovering, keeps two processes opening the
        // study at once from recovering the same journal twice.
        const auto lockFree = registry::lockJournalIfFree;
        // Left by a kill between creating a journal and its first block (header only): nothing to keep.
        for (const QString& f : jd.entryList({QStringLiteral("*.part.new")}, QDir::Files)) {
            const int fd = lockFree(jd.filePath(f));
            if (fd < 0) continue;
            QFile::remove(jd.filePath(f));
            ::close(fd);
        }
        for (const QString& f : jd.entryList({QStringLiteral("*.part")}, QDir::Files)) {
            const QString path = jd.filePath(f);
            const int lockFd = lockFree(path);
            if (lockFd < 0) continue;
            struct Unlock {
                int fd;
                ~Unlock() { ::close(fd); }
            } unlock{lockFd};
            // Only a journal that cannot be read is set aside (and said); one that cannot be *stored*
            // now (a full disk, trials/ not a folder) is kept for the next opening, and said too.
            RecoveredJournal j;
            try {
                j = readJournal(path.toStdString());
            } catch (const std::exception& e) {
                const QString aside = path + ".unreadable";
                QFile::rename(path, aside);
                journalProblems_ << QStringLiteral("%1: unreadable (%2); set aside as %3, nothing recovered")
                                        .arg(path, QString::fromStdString(e.what()), aside);
                try {
                    audit(QStringLiteral("recover-failed"), QStringLiteral("trials"), f,
                          QString::fromStdString(e.what()));
                } catch (const StorageError&) {  // the registry cannot be written now: said above
                }
                continue;
            }
            try {
                if (j.recording.samples() == 0) {
                    QFile::remove(path);  // nothing was recorded before the stop
                    continue;
                }
                // Already stored (the process died between storing and removing the journal)? The trial
                // file is complete (written atomically); if its registry row was not written yet (the
                // GUI writes the file in a worker, the row afterwards), the row is made from the file.
                const QString uuid = QString::fromStdString(j.info.uuid);
                if (!uuid.isEmpty() && QFile::exists(trialPath(uuid))) {
                    auto q = exec(connection_, QStringLiteral("SELECT COUNT(*) FROM trials WHERE uuid = ?"),
                                  {uuid});
                    if (q.next() && q.value(0).toInt() == 0) {
                        std::vector<std::string> why;
                        if (!indexTrialFile(trialPath(uuid), &why))
                            throw StorageError(why.empty() ? std::string("not registered") : why.front());
                        recovered_.push_back(uuid);
                    }
                    QFile::remove(path);
                    continue;
                }
                const TrialResult r = analyze(j.recording, AnalysisOptions{});
                const std::string loss = j.lossText();
                j.info.notes = "recovered from the acquisition journal: " + std::to_string(j.blocks) +
                               " block(s), " + std::to_string(j.recording.samples()) + " samples" +
                               (loss.empty() ? "" : " (" + loss + ")");
                storeTrial(j.recording, j.info, &r);
                QFile::remove(path);
                recovered_.push_back(uuid);
                if (!j.gaps.empty())  // damage in the middle: the user is told what was lost
                    journalProblems_ << QStringLiteral("%1: damaged; recovered as trial %2 with losses: %3")
                                            .arg(path, uuid, QString::fromStdString(loss));
            } catch (const std::exception& e) {
                journalProblems_ << QStringLiteral(
                                        "%1: a recording interrupted last time could not be stored (%2); "
                                        "the journal is kept and recovered at the next opening")
                                        .arg(path, QString::fromStdString(e.what()));
                try {
                    audit(QStringLiteral("recover-failed"), QStringLiteral("trials"), f,
                          QString::fromStdString(e.what()));
                } catch (const StorageError&) {  // the registry cannot be written now: said above
                }
            }
        }
    }
}

Study::~Study() {
    {
        QSqlDatabase db = QSqlDatabase::database(connection_, false);
        if (db.isValid()) db.close();
    }
    QSqlDatabase::removeDatabase(connection_);
    registry::setDescription(connection_, {});
}

int Study::schemaVersion() const {
    if (isServer(connection_)) {
        auto has = exec(connection_, QStringLiteral("SELECT to_regclass('registry_meta') IS NOT NULL"));
        if (!has.next() || !has.value(0).toBool()) return 0;
        auto q =
            exec(connection_, QStringLiteral("SELECT value FROM registry_meta WHERE key = 'schema_version'"));
        return q.next() ? q.value(0).toInt() : 0;
    }
    auto q = exec(connection_, QStringLiteral("PRAGMA user_version"));
    return q.next() ? q.value(0).toInt() : 0;
}

void Study::migrate() {
    const bool pg = isServer(connection_);
    const QString where = registryDescription();
    // One transaction for all steps: a failed migration leaves the old schema untouched. On a server
    // the steps are serialised between workstations by a transaction-level advisory lock.
    registry::write(connection_, [&] {
        if (pg) exec(connection_, QStringLiteral("SELECT pg_advisory_xact_lock(1398230083)"));
        const int v = schemaVersion();
        if (v > kRegistrySchemaVersion)
            throw StorageError((where + ": schema version " + QString::number(v) +
                                " is newer than this software supports (" +
                                QString::number(kRegistrySchemaVersion) + ")")
                                   .toStdString());
        if (v == kRegistrySchemaVersion) return;
        auto run = [&](const char* sql) {
            exec(connection_, registry::ddl(connection_, QString::fromLatin1(sql)));
        };
        if (v < 1) {
            run("CREATE TABLE patients (id {pk}, mrn TEXT, name TEXT NOT NULL, birth_date TEXT, sex TEXT,"
                " height_cm {real} NOT NULL, mass_kg {real} NOT NULL, notes TEXT, dominant_side TEXT,"
                " deleted INTEGER NOT NULL DEFAULT 0, created_utc TEXT NOT NULL)");
            // Listing and searching by name regardless of case (SQLite's NOCASE; lower() on a server,
            // whose text_pattern_ops serve a prefix search).
            run(pg ? "CREATE INDEX patients_name ON patients (lower(name) text_pattern_ops)"
                   : "CREATE INDEX patients_name ON patients(name COLLATE NOCASE)");
            run(pg ? "CREATE INDEX patients_mrn ON patients (mrn text_pattern_ops)"
                   : "CREATE INDEX patients_mrn ON patients(mrn)");
            run("CREATE TABLE sessions (id {pk}, patient_id {bigint} NOT NULL REFERENCES patients(id),"
                " started_utc TEXT NOT NULL, examiner TEXT, notes TEXT, deleted INTEGER NOT NULL DEFAULT 0)");
            run("CREATE TABLE trials (uuid TEXT PRIMARY KEY, patient_id {bigint} NOT NULL REFERENCES "
                "patients(id), session_id {bigint} REFERENCES sessions(id), protocol TEXT, condition TEXT,"
                " repetition INTEGER, status TEXT NOT NULL, device TEXT, recorded_utc TEXT, duration_s "
                "{real},"
                " samples {bigint}, summary_json TEXT, deleted INTEGER NOT NULL DEFAULT 0)");
            run("CREATE INDEX trials_patient ON trials(patient_id)");
            run("CREATE TABLE audit_log (id {pk}, at_utc TEXT NOT NULL, who TEXT NOT NULL,"
                " action TEXT NOT NULL, tbl TEXT NOT NULL, row_key TEXT, detail TEXT)");
        }
        if (v < 2) {
            // v2: review of trials (accept / reject with a reason, notes) and the time of a soft delete.
            run("ALTER TABLE trials ADD COLUMN review_status TEXT NOT NULL DEFAULT 'pending'");
            run("ALTER TABLE trials ADD COLUMN review_reason TEXT");
            run("ALTER TABLE trials ADD COLUMN notes TEXT");
            run("ALTER TABLE patients ADD COLUMN deleted_utc TEXT");
            run("ALTER TABLE trials ADD COLUMN deleted_utc TEXT");
        }
        if (v < 4)  // v4: the trials whose files a batch is rewriting (resynchronised after a kill)
            run("CREATE TABLE pending_results (uuid TEXT PRIMARY KEY)");
        if (v < 5) {
            // v5: the workstation of each audit entry; a live MRN unique in the database itself (two
            // workstations adding the same MRN at once); a patient's last visit from an index of the live
            // trials (an index-only scan per patient).
            run("ALTER TABLE audit_log ADD COLUMN workstation TEXT");
            run("CREATE UNIQUE INDEX patients_mrn_live ON patients(mrn) WHERE deleted = 0 AND mrn IS NOT NULL"
                " AND mrn <> ''");
            run("CREATE INDEX trials_patient_time ON trials(patient_id, recorded_utc) WHERE deleted = 0");
            // The trials a re-analysis spread over workstations has still to do (a server's registry;
            // taken_by and taken_utc: the workstation working on it, since when).
            run("CREATE TABLE work_queue (uuid TEXT PRIMARY KEY, taken_by TEXT, taken_utc TEXT)");
            run("CREATE TABLE work_job (id INTEGER PRIMARY KEY CHECK (id = 1), conventions TEXT NOT NULL,"
                " started_by TEXT, started_utc TEXT)");
        }
        if (pg) {
            run("CREATE TABLE IF NOT EXISTS registry_meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
            if (v == 0) setUpServerRoles();
            exec(connection_,
                 QStringLiteral("INSERT INTO registry_meta (key, value) VALUES ('schema_version', ?) ON "
                                "CONFLICT (key) DO UPDATE SET value = excluded.value"),
                 {QString::number(kRegistrySchemaVersion)});
        } else {
            exec(connection_, QStringLiteral("PRAGMA user_version = %1").arg(kRegistrySchemaVersion));
        }
        if (v > 0)
            audit(QStringLiteral("migrate"), QStringLiteral("schema"), QString::number(v),
                  QStringLiteral("schema %1 → %2").arg(v).arg(kRegistrySchemaVersion));
    });
}

void Study::audit(const QString& action, const QString& table, const QString& key, const QString& detail) {
    exec(connection_,
         QStringLiteral("INSERT INTO audit_log (at_utc, who, workstation, action, tbl, row_key, detail)"
                        " VALUES (?, ?, ?, ?, ?, ?, ?)"),
         {QDateTime::currentDateTimeUtc().toString(Qt::ISODate), user_, workstation_, action, table, key,
          detail});
}

QString Study::trialPath(const QString& uuid) const {
    if (!isTrialUuid(uuid)) throw StorageError("'" + uuid.left(60).toStdString() + "' is not a trial uuid");
    return dir_ + "/trials/" + uuid + ".h5";
}

QString Study::storeTrial(const Recording& rec, TrialInfo info, const TrialResult* result) {
    if (info.uuid.empty()) info.uuid = newUuid().toStdString();
    if (info.recorded_utc.empty())
        info.recorded_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    writeTrialFile(trialPath(QString::fromStdString(info.uuid)).toStdString(), rec, info, result);
    return registerTrial(info, rec.duration(), static_cast<qint64>(rec.recordedSamples()), result);
}

QString Study::registerTrial(const TrialInfo& info, double duration_s, qint64 samples,
                             const TrialResult* result) {
    const QString uuid = QString::fromStdString(info.uuid);
    QJsonObject summary;
    if (result)
        for (const char* id : {"cop.ellipse_area_95", "cop.mean_velocity", "cop.mean_power_frequency",
                               "cop.path_length", "com.equilibrium_score"})
            if (auto v = result->measures.value(id)) summary[id] = *v;
    registry::write(connection_, [&] {
        exec(
            connection_,
            QStringLiteral(
                "INSERT INTO trials (uuid, patient_id, protocol, condition, repetition, status, device,"
                " recorded_utc, duration_s, samples, summary_json) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
            {uuid, QString::fromStdString(info.patient_id).toLongLong(),
             QString::fromStdString(info.protocol), QString::fromStdString(info.condition), info.repetition,
             QString::fromStdString(info.status), QString::fromStdString(info.device),
             QString::fromStdString(info.recorded_utc), duration_s, samples,
             QString::fromUtf8(QJsonDocument(summary).toJson(QJsonDocument::Compact))});
        audit(QStringLiteral("create"), QStringLiteral("trials"), uuid,
              QString::fromStdString(info.condition));
    });
    return uuid;
}

namespace {
QString summaryJson(const std::vector<std::pair<std::string, std::optional<double>>>& m) {
    QJsonObject o;
    for (const auto& [id, v] : m)
        if (v) o[QString::fromStdString(id)] = *v;
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}
const char* kSummaryIds[] = {"cop.ellipse_area_95", "cop.mean_velocity", "cop.mean_power_frequency",
                             "cop.path_length", "com.equilibrium_score"};
// Re-analyses one trial file with `opt` and rewrites its results atomically; its new registry
// summary (JSON).
QString reanalyzeFile(const QString& path, const AnalysisOptions& opt) {
    TrialFileContents c = readTrialFile(path.toStdString(), false, TrialSource::OwnStudy);
    const TrialResult r = analyze(c.recording, opt);
    rewriteTrialResults(path.toStdString(), c.recording, c.info, r);
    std::vector<std::pair<std::string, std::optional<double>>> sum;
    for (const char* id : kSummaryIds) sum.emplace_back(id, r.measures.value(id));
    return summaryJson(sum);
}
// The registry's summary of a trial, from the results stored in its file.
QString summaryOfFile(const TrialFileContents& c) {
    std::vector<std::pair<std::string, std::optional<double>>> sum;
    for (const char* id : kSummaryIds)
        for (const auto& m : c.measures)
            if (m.id == id) sum.emplace_back(id, m.value);
    return summaryJson(sum);
}
}  // namespace

bool isTrialUuid(const QString& s) {
    // The form newUuid() writes: 8-4-4-4-12 hexadecimal digits, nothing a path could be built from.
    static const QRegularExpression re(
        QStringLiteral("^[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}$"));
    return re.match(s).hasMatch();
}

bool Study::indexTrialFile(const QString& path, std::vector<std::string>* errors) {
    try {
        const TrialFileContents c = readTrialFile(path.toStdString());
        // The row is keyed by the file's name, which must be a trial uuid; a uuid inside the file
        // that differs (or is not a uuid: "../../x") is refused, never used to build a path.
        const QString uuid = QFileInfo(path).completeBaseName();
        if (!isTrialUuid(uuid))
            throw StorageError(path.toStdString() + ": not a trial file name (expected <uuid>.h5)");
        if (!c.info.uuid.empty() && QString::fromStdString(c.info.uuid) != uuid)
            throw StorageError(path.toStdString() + ": its uuid attribute '" + c.info.uuid.substr(0, 60) +
                               "' is not its file name's; not indexed");
        const qint64 pid = QString::fromStdString(c.info.patient_id).toLongLong();
        registry::write(connection_, [&] {
            auto has = exec(connection_, QStringLiteral("SELECT COUNT(*) FROM patients WHERE id = ?"), {pid});
            if (has.next() && has.value(0).toInt() == 0)
                exec(connection_,
                     QStringLiteral("INSERT INTO patients (id, name, height_cm, mass_kg, created_utc, notes) "
                                    "VALUES (?, ?, ?, ?, ?, ?)"),
                     {pid, QStringLiteral("(patient %1, rebuilt from trial files)").arg(pid),
                      c.recording.subject.height_m.value_or(1.70) * 100.0,
                      c.recording.subject.mass_kg.value_or(70.0),
                      QDateTime::currentDateTimeUtc().toString(Qt::ISODate),
                      QStringLiteral("re-created by rebuild-index from the subject snapshot of trial %1")
                          .arg(uuid)});
            // A patient re-created with the file's id: a server's identity then continues above it.
            if (isServer(connection_))
                exec(connection_, QStringLiteral("SELECT setval(pg_get_serial_sequence('patients', 'id'),"
                                                 " GREATEST((SELECT MAX(id) FROM patients), 1))"));
            exec(connection_,
                 QStringLiteral(
                     "INSERT INTO trials (uuid, patient_id, protocol, condition, repetition, status,"
                     " device, recorded_utc, duration_s, samples, summary_json) VALUES (?, ?, ?, ?, ?,"
                     " ?, ?, ?, ?, ?, ?) ON CONFLICT (uuid) DO UPDATE SET patient_id ="
                     " excluded.patient_id, protocol = excluded.protocol, condition = excluded.condition,"
                     " repetition = excluded.repetition, status = excluded.status, device ="
                     " excluded.device, recorded_utc = excluded.recorded_utc, duration_s ="
                     " excluded.duration_s, samples = excluded.samples, summary_json ="
                     " excluded.summary_json"),
                 {uuid, pid, QString::fromStdString(c.info.protocol),
                  QString::fromStdString(c.info.condition), c.info.repetition,
                  QString::fromStdString(c.info.status), QString::fromStdString(c.info.device),
                  QString::fromStdString(c.info.recorded_utc), c.recording.duration(),
                  static_cast<qint64>(c.recording.recordedSamples()), summaryOfFile(c)});
            audit(QStringLiteral("rebuild"), QStringLiteral("trials"), uuid, QFileInfo(path).fileName());
        });
        return true;
    } catch (const std::exception& e) {
        if (errors) errors->push_back(e.what());
        return false;
    }
}

std::size_t Study::rebuildIndex(std::vector<std::string>* errors) {
    const BatchLock lock(*this, QStringLiteral("an index rebuild"));
    QDir td(dir_ + "/trials");
    std::size_t written = 0;
    for (const QString& f : td.entryList({QStringLiteral("*.h5")}, QDir::Files))
        if (indexTrialFile(td.filePath(f), errors)) ++written;
    return written;
}

void Study::resyncPendingResults() {
    QStringList uuids;
    for (auto q = exec(connection_, QStringLiteral("SELECT uuid FROM pending_results")); q.next();)
        uuids << q.value(0).toString();
    if (uuids.isEmpty()) return;
    std::optional<BatchLock> lock;
    try {
        lock.emplace(*this, QStringLiteral("resynchronising results"));
    } catch (const StorageError&) {
        return;  // the batch that wrote them is still running
    }
    // A batch killed while rewriting: each file is whole (old or new results, written atomically);
    // the registry's summary is taken from the file, so that the two agree again.
    for (const QString& uuid : uuids) {
        try {
            const bool file = isTrialUuid(uuid) && QFile::exists(trialPath(uuid));
            const QString summary = file ? summaryOfFile(readTrialFile(trialPath(uuid).toStdString(), false,
                                                                       TrialSource::OwnStudy))
                                         : QString();
            registry::write(connection_, [&] {
                if (file)
                    exec(connection_, QStringLiteral("UPDATE trials SET summary_json = ? WHERE uuid = ?"),
                         {summary, uuid});
                exec(connection_, QStringLiteral("DELETE FROM pending_results WHERE uuid = ?"), {uuid});
            });
        } catch (const std::exception& e) {  // damaged: said, and tried again at the next opening
            journalProblems_ << QStringLiteral(
                                    "trial %1: its results could not be brought in step with "
                                    "the registry after an interrupted batch (%2)")
                                    .arg(uuid, QString::fromStdString(e.what()));
        }
    }
    audit(QStringLiteral("resync"), QStringLiteral("trials"), QString::number(uuids.size()),
          QStringLiteral("%1 trial summary(ies) taken from their files after an interrupted batch")
              .arg(uuids.size()));
}

std::size_t Study::reanalyze(const AnalysisOptions& opt,
                             const std::function<bool(std::size_t, std::size_t)>& progress,
                             std::vector<std::string>* errors) {
    if (isServer(connection_)) return reanalyzeFromQueue(opt, progress, errors);
    const BatchLock lock(*this, QStringLiteral("a re-analysis"));
    const auto rows = listTrials();
    std::size_t done = 0;
    // Each trial file is replaced atomically on its own and its summary committed as soon as it is
    // (those finished together in one transaction). Before any file is touched, every trial is
    // marked pending in the registry; the mark goes in the transaction of its summary. A kill
    // leaves the marks of the files in flight, and the next opening takes their summaries from the
    // files (resyncPendingResults): the registry never keeps disagreeing with a file.
    registry::write(connection_, [&] {
        for (const auto& row : rows)
            exec(connection_,
                 QStringLiteral("INSERT INTO pending_results (uuid) VALUES (?) ON CONFLICT DO NOTHING"),
                 {row.uuid});
    });
    std::vector<std::pair<QString, QString>> pending;
    auto commit = [&] {
        if (pending.empty()) return;
        registry::write(connection_, [&] {
            for (const auto& [uuid, json] : pending) {
                exec(connection_, QStringLiteral("UPDATE trials SET summary_json = ? WHERE uuid = ?"),
                     {json, uuid});
                exec(connection_, QStringLiteral("DELETE FROM pending_results WHERE uuid = ?"), {uuid});
            }
        });
        pending.clear();
    };
    // Trials are re-analysed on the process' thread pool (QThreadPool::globalInstance()): reading
    // and rewriting a file take the HDF5 lock, the analysis runs in parallel. Only this thread
    // touches the registry (its SQLite connection belongs to it) and calls `progress`; it must not
    // be a thread of that pool itself.
    std::mutex m;
    std::condition_variable cv;
    std::vector<std::pair<QString, QString>> ready;  // finished, not yet in `pending`
    std::size_t finished = 0;                        // under m
    std::vector<std::size_t> order(rows.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    // Cancelling stops every trial not yet begun: QtConcurrent hands each thread a block of the
    // sequence, so QFuture::cancel alone let a whole block (most of a study) run on.
    std::atomic<bool> stop{false};
    QFuture<void> work = QtConcurrent::map(workPool(), order, [&](std::size_t i) {
        if (stop.load()) {
            {
                std::lock_guard g(m);
                ++finished;
            }
            cv.notify_one();
            return;
        }
        const QString path = trialPath(rows[i].uuid);
        std::optional<std::pair<QString, QString>> row;
        std::string error;
        try {
            row.emplace(rows[i].uuid, reanalyzeFile(path, opt));
        } catch (const std::exception& e) {
            error = e.what();
        }
        {
            std::lock_guard g(m);
            if (row) ready.push_back(std::move(*row));
            if (!error.empty() && errors) errors->push_back(error);
            ++finished;
        }
        cv.notify_one();
    });
    for (;;) {
        std::unique_lock g(m);
        cv.wait_for(g, std::chrono::milliseconds(100),
                    [&] { return !ready.empty() || finished == rows.size(); });
        for (auto& r : ready) pending.push_back(std::move(r));
        done += ready.size();
        ready.clear();
        const std::size_t f = finished;
        g.unlock();
        commit();  // each finished file's summary at once: a kill leaves at most those in flight stale
        if (f == rows.size() || work.isFinished()) break;
        if (progress && !progress(f, rows.size())) {
            stop = true;  // the trials in hand are finished, no new one is begun
            work.cancel();
            break;
        }
    }
    work.waitForFinished();
    {
        std::lock_guard g(m);
        for (auto& r : ready) pending.push_back(std::move(r));
        done += ready.size();
    }
    commit();
    // What is still marked was not rewritten (failed to read, or cancelled before it was taken):
    // its file and its summary are the old ones, still in step.
    exec(connection_, QStringLiteral("DELETE FROM pending_results"));
    if (progress) progress(rows.size(), rows.size());
    audit(QStringLiteral("reanalyze"), QStringLiteral("trials"), QString::number(done),
          QStringLiteral("%1 trial(s)").arg(done));
    return done;
}

std::size_t Study::reanalyzeFromQueue(const AnalysisOptions& opt,
                                      const std::function<bool(std::size_t, std::size_t)>& progress,
                                      std::vector<std::string>* errors) {
    // Shared: every workstation of this re-analysis at once; an export or a rebuild excluded.
    const BatchLock lock(*this, QStringLiteral("a re-analysis"), true);
    QStringList described;
    for (const auto& [k, v] : opt.conventions.describe())
        described << QString::fromStdString(k) + "=" + QString::fromStdString(v);
    const QString job = described.join(QLatin1Char(';'));
    // Join the re-analysis under way, or start one: every live trial queued.
    const qint64 total = registry::write(connection_, [&] {
        auto q = exec(connection_, QStringLiteral("SELECT conventions FROM work_job"));
        if (q.next()) {
            if (q.value(0).toString() != job)
                throw StorageError((dir_ +
                                    ": another workstation's re-analysis with other conventions is under "
                                    "way; join it with the same options, or wait for it to finish")
                                       .toStdString());
        } else {
            exec(connection_,
                 QStringLiteral(
                     "INSERT INTO work_job (id, conventions, started_by, started_utc) VALUES (1, ?, ?, ?)"),
                 {job, workstation_, QDateTime::currentDateTimeUtc().toString(Qt::ISODate)});
            exec(connection_, QStringLiteral("DELETE FROM work_queue"));
            exec(connection_,
                 QStringLiteral("INSERT INTO work_queue (uuid) SELECT uuid FROM trials WHERE deleted = 0"));
            audit(QStringLiteral("reanalyze-start"), QStringLiteral("trials"), {}, job);
        }
        auto n = exec(connection_, QStringLiteral("SELECT COUNT(*) FROM work_queue"));
        return n.next() ? n.value(0).toLongLong() : 0;
    });
    constexpr int kTake = 8;  // trials taken at a time: a few seconds of work, then committed
    const auto stale = [] {   // a claim older than this is a dead workstation's: taken again
        return QDateTime::currentDateTimeUtc().addSecs(-600).toString(Qt::ISODate);
    };
    std::size_t done = 0;
    bool cancelled = false;
    qint64 remaining = total;
    QElapsedTimer counted;
    for (;;) {
        QStringList taken;
        registry::write(
            connection_,
            [&] {
                taken.clear();
                auto q =
                    exec(connection_,
                         QStringLiteral(
                             "UPDATE work_queue SET taken_by = ?, taken_utc = ? WHERE uuid IN (SELECT "
                             "uuid FROM work_queue WHERE taken_by IS NULL OR taken_utc < ? ORDER BY uuid "
                             "LIMIT %1 FOR UPDATE SKIP LOCKED) RETURNING uuid")
                             .arg(kTake),
                         {workstation_, QDateTime::currentDateTimeUtc().toString(Qt::ISODate), stale()});
                while (q.next()) taken << q.value(0).toString();
            },
            registry::Isolation::ReadCommitted);
        if (taken.isEmpty()) break;
        // The files on the thread pool (reading and rewriting take the HDF5 lock, the analyses run
        // in parallel); the summaries and the queue in one transaction on this thread.
        struct Outcome {
            QString uuid, summary, error;
        };
        const QList<Outcome> outcomes =
            QtConcurrent::blockingMapped(workPool(), taken, [&](const QString& uuid) -> Outcome {
                try {
                    return {uuid, reanalyzeFile(trialPath(uuid), opt), {}};
                } catch (const std::exception& e) {
                    return {uuid, {}, QString::fromStdString(e.what())};
                }
            });
        registry::write(connection_, [&] {
            for (const Outcome& o : outcomes) {
                if (o.error.isEmpty())
                    exec(connection_, QStringLiteral("UPDATE trials SET summary_json = ? WHERE uuid = ?"),
                         {o.summary, o.uuid});
                exec(connection_, QStringLiteral("DELETE FROM work_queue WHERE uuid = ?"), {o.uuid});
            }
        });
        for (const Outcome& o : outcomes) {
            if (o.error.isEmpty())
                ++done;
            else if (errors)
                errors->push_back(o.error.toStdString());
        }
        // What is left, counted at most every 2 s (a count of a million-row queue takes ~0.1 s, as
        // long as a batch's work); in between, the last count less what this workstation did.
        if (!counted.isValid() || counted.elapsed() > 2000) {
            auto left = exec(connection_, QStringLiteral("SELECT COUNT(*) FROM work_queue"));
            remaining = left.next() ? left.value(0).toLongLong() : 0;
            counted.start();
        } else {
            remaining = std::max<qint64>(0, remaining - static_cast<qint64>(outcomes.size()));
        }
        if (progress &&
            !progress(static_cast<std::size_t>(total - remaining), static_cast<std::size_t>(total))) {
            cancelled = true;
            break;
        }
    }
    // The last workstation out closes the job; a cancelled one leaves the rest to the others (or
    // to the next `batch --reanalyze` with the same options).
    registry::write(connection_, [&] {
        if (!cancelled)
            exec(connection_,
                 QStringLiteral("DELETE FROM work_job WHERE NOT EXISTS (SELECT 1 FROM work_queue)"));
        audit(QStringLiteral("reanalyze"), QStringLiteral("trials"), QString::number(done),
              QStringLiteral("%1 trial(s) on %2%3")
                  .arg(done)
                  .arg(workstation_, cancelled ? " (cancelled)" : ""));
    });
    if (progress && !cancelled) progress(static_cast<std::size_t>(total), static_cast<std::size_t>(total));
    return done;
}

int Study::nextRepetition(qint64 patientId, const std::string& condition, const QString& day) const {
    auto q = exec(connection_,
                  QStringLiteral("SELECT MAX(repetition) FROM trials WHERE deleted = 0 AND patient_id = ? AND"
                                 " condition = ? AND substr(recorded_utc, 1, 10) = ?"),
                  {patientId, QString::fromStdString(condition), day});
    return q.next() && !q.value(0).isNull() ? q.value(0).toInt() + 1 : 1;
}

void Study::numberAsNextRepetition(TrialInfo& info) const {
    if (info.recorded_utc.empty())
        info.recorded_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    info.repetition = nextRepetition(QString::fromStdString(info.patient_id).toLongLong(), info.condition,
                                     QString::fromStdString(info.recorded_utc).left(10));
}

std::vector<TrialRow> Study::selectTrials(const QString& where, const QVariantList& args) const {
    auto q =
        exec(connection_,
             QStringLiteral("SELECT uuid, patient_id, protocol, condition, status, device, recorded_utc,"
                            " repetition, duration_s, samples, summary_json, review_status, review_reason,"
                            " notes FROM trials WHERE ") +
                 where,
             args);
    std::vector<TrialRow> out;
    while (q.next()) {
        TrialRow t;
        t.uuid = q.value(0).toString();
        t.patient_id = q.value(1).toLongLong();
        t.protocol = q.value(2).toString();
        t.condition = q.value(3).toString();
        t.status = q.value(4).toString();
        t.device = q.value(5).toString();
        t.recorded_utc = q.value(6).toString();
        t.repetition = q.value(7).toInt();
        t.duration_s = q.value(8).toDouble();
        t.samples = q.value(9).toLongLong();
        t.summary_json = q.value(10).toString();
        t.review_status = q.value(11).toString();
        t.review_reason = q.value(12).toString();
        t.notes = q.value(13).toString();
        out.push_back(t);
    }
    return out;
}

std::vector<TrialRow> Study::listTrials(std::optional<qint64> patientId) const {
    if (patientId)
        return selectTrials(QStringLiteral("deleted = 0 AND patient_id = ? ORDER BY recorded_utc"),
                            {*patientId});
    return selectTrials(QStringLiteral("deleted = 0 ORDER BY recorded_utc"));
}

std::vector<TrialRow> Study::deletedTrials(qint64 patientId) const {
    return selectTrials(QStringLiteral("deleted = 1 AND patient_id = ? ORDER BY recorded_utc DESC"),
                        {patientId});
}

std::optional<TrialRow> Study::trial(const QString& uuid) const {
    auto rows = selectTrials(QStringLiteral("deleted = 0 AND uuid = ?"), {uuid});
    if (rows.empty()) return std::nullopt;
    return rows.front();
}

void Study::setReview(const QString& uuid, const QString& status, const QString& reason,
                      const QString& notes) {
    if (status != QLatin1String("pending") && status != QLatin1String("accepted") &&
        status != QLatin1String("rejected"))
        throw StorageError("trial " + uuid.toStdString() + ": review status '" + status.toStdString() +
                           "' is not one of pending, accepted, rejected");
    if (status == QLatin1String("rejected") && reason.trimmed().isEmpty())
        throw StorageError("trial " + uuid.toStdString() + ": a reason is required to reject a trial");
    const auto old = trial(uuid);
    if (!old) throw StorageError("trial " + uuid.toStdString() + ": no such trial");
    registry::write(connection_, [&] {
        exec(connection_,
             QStringLiteral(
                 "UPDATE trials SET review_status = ?, review_reason = ?, notes = ? WHERE uuid = ?"),
             {status, reason, notes, uuid});
        audit(QStringLiteral("review"), QStringLiteral("trials"), uuid,
              QStringLiteral("review: %1 → %2%3")
                  .arg(old->review_status, status,
                       reason.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(reason)));
    });
}

int ageYears(const QString& birthIso, const QDate& on) {
    const QDate b = QDate::fromString(birthIso, Qt::ISODate);
    if (!b.isValid() || !on.isValid()) return -1;
    int a = on.year() - b.year();
    if (on.month() < b.month() || (on.month() == b.month() && on.day() < b.day())) --a;
    return a;
}

}  // namespace swaylab
