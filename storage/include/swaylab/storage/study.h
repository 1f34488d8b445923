#pragma once
// A study folder: the registry (<study>/study.sqlite, or a PostgreSQL server named in
// <study>/registry.conf) + trials/<uuid>.h5 + journal/<workstation>/.
// Registry access goes through Qt Sql, one code path for both drivers: bound parameters only,
// transactions for changes (SERIALIZABLE on a server, retried with backoff). SQLite: WAL mode,
// foreign keys, a busy timeout for concurrent GUI and CLI processes.
#include <QDate>
#include <QString>
#include <QVariant>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "swaylab/devices/device_settings.h"
#include "swaylab/storage/registry.h"
#include "swaylab/storage/trial_file.h"

namespace swaylab {

inline constexpr int kRegistrySchemaVersion = 5;  // 1: first release; 2: trial review, delete times;
                                                  // 3: unique MRNs; 4: results being rewritten;
                                                  // 5: audit workstation, MRNs unique in the database

/// The registry file is damaged (or empty beside trial files): the message names it and says how to
/// rebuild it; `batch --rebuild-index` sets it aside.
class DamagedRegistryError : public StorageError {
  public:
    using StorageError::StorageError;
};
/// The study's registry server cannot be reached (or refused the sign-in): the message names it.
class ServerUnreachableError : public StorageError {
  public:
    using StorageError::StorageError;
};

/// Who signs in to a registry server (the GUI asks; empty: PGUSER or registry.conf's user, and
/// libpq's own password means).
struct SignIn {
    QString role, password;
};

/// What `study info` says about a study's registry.
struct RegistryInfo {
    QString engine;    // sqlite | postgresql
    QString location;  // the file, or the server's description
    QString url;       // the server's URL (no password), empty for SQLite
    int schema_version = 0;
    qint64 patients = 0, trials = 0, audit_entries = 0;
    QStringList workstations;  // seen in the audit log and in journal/
    QString role;              // the server role signed in as, and whether it may delete
    bool can_delete = true;
};

struct Patient {
    qint64 id = 0;
    QString mrn, name, birth_date /* YYYY-MM-DD */, sex /* F|M|X */, notes, dominant_side;
    double height_cm = 0, mass_kg = 0;
    QString last_visit;  // filled by listPatients
};

struct TrialRow {
    QString uuid;
    qint64 patient_id = 0;
    QString protocol, condition, status, device, recorded_utc;
    int repetition = 1;
    double duration_s = 0;
    qint64 samples = 0;
    QString summary_json;                               // key measures for lists and trends
    QString review_status = QStringLiteral("pending");  // pending | accepted | rejected
    QString review_reason, notes;
};

class Study {
  public:
    /// Opens or creates the study at `dir`; throws StorageError naming the path and the cause.
    explicit Study(const QString& dir, const QString& user = {}, const SignIn& signIn = {});
    /// Creates the registry of a new study at `dir` on `server` (its database must exist and hold no
    /// SwayLab registry): the schema, the roles swaylab_examiner and swaylab_admin with their
    /// rights, then <dir>/registry.conf. Throws StorageError naming what is in the way.
    static void initOnServer(const QString& dir, const RegistryServer& server);
    /// Copies the SQLite registry of the study at `dir` (patients, sessions, trials, audit, reviews)
    /// to `server`, checks every table's count, then switches the study over: study.sqlite is kept
    /// as study.sqlite.migrated-<UTC time> for a rollback. Returns the counts copied, by table.
    static std::vector<std::pair<QString, qint64>> migrateToServer(const QString& dir,
                                                                   const RegistryServer& server);
    /// Where the registry is, its schema version, what it holds and the workstations seen.
    RegistryInfo info() const;
    /// The registry's server, or nullopt for study.sqlite.
    const std::optional<RegistryServer>& server() const { return server_; }
    /// How messages name the registry: "<dir>/study.sqlite" or "PostgreSQL server H:P, database D".
    QString registryDescription() const;
    QString workstation() const { return workstation_; }
    /// Whether the signed-in role may delete and restore (always with SQLite; on a server, members of
    /// swaylab_admin and the schema's owner).
    bool canDelete() const;
    /// The server role signed in as (empty for SQLite).
    QString role() const;
    /// Journals of this workstation still waiting (a trial whose registration failed: the server was
    /// down); tries to register them now. Returns how many are still waiting (not counting one
    /// being recorded).
    std::size_t registerWaitingTrials();
    ~Study();
    Study(const Study&) = delete;
    Study& operator=(const Study&) = delete;

    QString dir() const { return dir_; }
    /// What is wrong with the registry file of the study at `dir` before it is opened: empty while
    /// trial files exist, or not an SQLite database; empty when it is sound or absent.
    static QString registryProblem(const QString& dir);
    /// Moves a damaged registry (and its -wal, -shm) aside as study.sqlite.damaged-<UTC time>, for
    /// rebuildIndex() on a fresh one; returns the new path (empty when there was none).
    static QString setRegistryAside(const QString& dir);
    QString trialPath(const QString& uuid) const;
    QString journalPath(const QString& uuid) const;
    /// The device settings of the study (<study>/devices.json), by kind of device ("serial", ...);
    /// empty when there are none. Throws StorageError naming the file and the key for a bad one.
    std::map<std::string, DeviceSettings> deviceSettings() const;
    /// Replaces one kind's settings (empty settings remove it); written atomically.
    void setDeviceSettings(const std::string& kind, const DeviceSettings& s);
    /// Journals found unfinished when the study was opened and turned into `recovered` trials.
    const std::vector<QString>& recovered() const { return recovered_; }
    /// Journals that could not be recovered when the study was opened, one line each with the path
    /// and what was done (set aside as unreadable, or kept for the next try).
    const QStringList& journalProblems() const { return journalProblems_; }
    /// SQLite's integrity check ("ok" when the registry is sound).
    QString integrityCheck() const;
    int schemaVersion() const;
    /// SQLite's data_version: changes when another connection commits (a second workstation or
    /// the CLI changed the study), not for this connection's own changes.
    qint64 dataVersion() const;

    qint64 addPatient(const Patient& p);
    std::vector<Patient> listPatients(const QString& search = {}) const;
    std::optional<Patient> patient(qint64 id) const;
    /// Validated update; the audit log records each changed field as "field: old → new".
    void editPatient(qint64 id, const Patient& p);
    /// Soft delete and restore: rows stay in the registry (and trial files on disk), hidden from lists.
    void deletePatient(qint64 id);
    void restorePatient(qint64 id);
    void deleteTrial(const QString& uuid);
    void restoreTrial(const QString& uuid);
    /// A patient's soft-deleted trials (newest first), for restoring them.
    std::vector<TrialRow> deletedTrials(qint64 patientId) const;
    /// Sets or changes a trial's condition (an id such as eo-firm, or empty for none): in its file
    /// (rewritten atomically, results kept) and in its registry row, audited as "condition: a → b".
    /// Throws StorageError for an unknown trial.
    void setTrialCondition(const QString& uuid, const QString& condition);
    std::vector<Patient> deletedPatients() const;

    /// Writes the trial file atomically, then its registry row in one transaction.
    QString storeTrial(const Recording& rec, TrialInfo info, const TrialResult* result);
    /// The registry half of storeTrial, for a trial file already written at trialPath(info.uuid)
    /// (by a worker thread: the registry connection belongs to the thread that opened the study).
    /// `info.uuid` and `info.recorded_utc` must be set.
    QString registerTrial(const TrialInfo& info, double duration_s, qint64 samples,
                          const TrialResult* result);
    std::vector<TrialRow> listTrials(std::optional<qint64> patientId = std::nullopt) const;
    /// The repetition number for a new trial of this patient and condition recorded on `day`
    /// (YYYY-MM-DD, UTC, as recorded_utc begins): one more than the highest stored that day, 1 for
    /// the first. Imports number their trials with it, as a guided protocol does.
    int nextRepetition(qint64 patientId, const std::string& condition, const QString& day) const;
    /// For a trial about to be stored: recorded now (UTC) unless it has a time, and numbered with
    /// nextRepetition() for its patient, condition and day.
    void numberAsNextRepetition(TrialInfo& info) const;
    std::optional<TrialRow> trial(const QString& uuid) const;
    /// The clinician's review: accepted or rejected (a reason is required to reject), and notes.
    /// Audited; throws StorageError for an unknown trial or status.
    void setReview(const QString& uuid, const QString& status, const QString& reason, const QString& notes);

    /// Rebuilds the trial rows from the trial files alone (a patient missing from the registry is
    /// re-created from the file's subject snapshot). Returns the number of rows written; files that
    /// cannot be read are listed in `errors` and skipped.
    std::size_t rebuildIndex(std::vector<std::string>* errors = nullptr);
    /// Re-analyses every trial with `opt`, rewriting each file's results atomically and its summary.
    /// `progress(done, total)` may return false to cancel. Returns the number re-analysed (here).
    /// With the registry on a server, every workstation running it with the same conventions
    /// shares the work: the trials are taken from a queue in the database (work_queue), so that a
    /// million-trial re-analysis scales with the machines.
    std::size_t reanalyze(const AnalysisOptions& opt,
                          const std::function<bool(std::size_t, std::size_t)>& progress = {},
                          std::vector<std::string>* errors = nullptr);

  private:
    // The patients matching an SQL condition (and ORDER BY) on patients p, with their last visit.
    std::vector<Patient> selectPatients(const QString& where, const QVariantList& args = {}) const;
    // The trial rows matching an SQL condition (and ORDER BY) on the trials table.
    std::vector<TrialRow> selectTrials(const QString& where, const QVariantList& args = {}) const;
    /// Writes (or replaces) the registry row of one trial file, and its patient if missing.
    bool indexTrialFile(const QString& path, std::vector<std::string>* errors);
    void migrate();
    /// reanalyze() with the registry on a server: this workstation joins (or starts) the study's
    /// re-analysis and takes its trials from the queue table, a few at a time, beside the others.
    std::size_t reanalyzeFromQueue(const AnalysisOptions& opt,
                                   const std::function<bool(std::size_t, std::size_t)>& progress,
                                   std::vector<std::string>* errors);
    void openServer(const SignIn& signIn);
    void openSqlite();
    void setUpServerRoles();
    /// The journal folders this workstation recovers: its own, then the pre-network layout's.
    QStringList journalFolders() const;
    friend class BatchLock;
    /// Throws StorageError naming the other patient when a live patient other than `self` has `mrn`.
    void checkMrnFree(const QString& mrn, qint64 self) const;
    void recoverJournals();
    void resyncPendingResults();
    void removeStaleTemporaries();
    void setDeleted(const QString& table, const QString& keyColumn, const QVariant& key, bool deleted);
    std::vector<QString> recovered_;
    QStringList journalProblems_;
    void audit(const QString& action, const QString& table, const QString& key, const QString& detail);
    QString dir_, connection_, user_, workstation_;
    std::optional<RegistryServer> server_;
};

/// The study-wide lock of batch operations (re-analysis, index rebuild, export), in every process:
/// an flock on <study>/.batch.lock, released when this goes. A second batch operation refuses at
/// once with StorageError naming the one that runs (what, process id, since when).
/// With the registry on a server, the lock is an advisory lock in its database (BatchLock(study)).
class BatchLock {
  public:
    BatchLock(const QString& studyDir, const QString& what);
    /// `shared`: several holders at once (the workstations of one re-analysis on a server), none
    /// beside an exclusive holder.
    BatchLock(const Study& study, const QString& what, bool shared = false);
    ~BatchLock();
    BatchLock(const BatchLock&) = delete;
    BatchLock& operator=(const BatchLock&) = delete;
    BatchLock(BatchLock&& o) noexcept;
    BatchLock& operator=(BatchLock&& o) noexcept;

  private:
    void release();
    int fd_ = -1;
    QString connection_;  // the server connection holding the advisory lock
};

QString newUuid();
/// Whether `s` has the form newUuid() gives (lower-case 8-4-4-4-12 hexadecimal digits): the only
/// trial ids from which a path is built.
bool isTrialUuid(const QString& s);

/// Age in whole years on `on` from an ISO birth date (YYYY-MM-DD); −1 when either is unknown.
int ageYears(const QString& birthIso, const QDate& on);

}  // namespace swaylab
