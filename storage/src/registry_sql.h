// Internal to swaylab_storage: the registry's SQL helpers, shared by the study's source files. One
// code path for both engines (Qt's QSQLITE and QPSQL drivers); where their SQL differs, the
// statement is chosen by isServer().
#pragma once

#include "swaylab/storage/study.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <chrono>
#include <thread>
#include <type_traits>

namespace swaylab::registry {

/// A serializable transaction lost to a concurrent one (SQLSTATE 40001, or a deadlock 40P01):
/// nothing of it was stored, and it may be run again.
class SerializationFailure : public StorageError {
  public:
    using StorageError::StorageError;
};
/// The connection to the server was lost before the change was committed: nothing of it was
/// stored; a new connection may run it again.
class ConnectionLost : public ServerUnreachableError {
  public:
    using ServerUnreachableError::ServerUnreachableError;
};

/// Opens and locks (flock) a journal that no one is recording into; returns the descriptor (closing
/// it unlocks), or -1 when it is being recorded (or is gone).
int lockJournalIfFree(const QString& path);

/// Whether the connection's registry is on a PostgreSQL server (else SQLite).
bool isServer(const QString& conn);
/// How messages name the connection's registry: "<study>/study.sqlite", or the server.
void setDescription(const QString& conn, const QString& description);
QString description(const QString& conn);
/// Closes and opens the connection again; false when the server cannot be reached.
bool reopen(const QString& conn);

/// Prepares and runs one statement on the named connection; throws StorageError naming the registry
/// and the driver's message (on one line) when it fails: SerializationFailure or ConnectionLost
/// where that is the cause. A read outside a transaction whose server connection had dropped is run
/// once more on a new connection.
QSqlQuery exec(const QString& conn, const QString& sql, const QVariantList& args = {});

/// The schema's SQL for the connection's engine: {pk} an auto-numbered integer key, {real} a double,
/// {bigint} a 64-bit integer.
QString ddl(const QString& conn, QString sql);

/// A registry transaction, SERIALIZABLE on a server: committed by commit(), which throws when it
/// could not be written (a full disk, a read-only or damaged file, a lost server), so that nothing
/// is reported done that is not stored; rolled back when it goes out of scope uncommitted.
enum class Isolation { Serializable, ReadCommitted };

class Transaction {
  public:
    explicit Transaction(const QString& conn, Isolation isolation = Isolation::Serializable);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

  private:
    QString conn_;
    bool done_ = false;
};

/// Runs `body` in a Transaction and commits it; on a serialization failure or a connection lost
/// before the commit, waits (50 ms, doubling) and runs it again, up to 7 times. `body` must touch
/// nothing but the registry (it may run more than once). Returns what `body` returns.
template <class F>
auto write(const QString& conn, F&& body, Isolation isolation = Isolation::Serializable) -> decltype(body()) {
    constexpr int kTries = 7;
    for (int attempt = 1;; ++attempt) {
        try {
            Transaction tx(conn, isolation);
            if constexpr (std::is_void_v<decltype(body())>) {
                body();
                tx.commit();
                return;
            } else {
                auto r = body();
                tx.commit();
                return r;
            }
        } catch (const SerializationFailure& e) {
            if (attempt == kTries)
                throw StorageError(std::string(e.what()) + " (given up after " + std::to_string(kTries) +
                                   " tries; nothing was stored)");
        } catch (const ConnectionLost& e) {
            if (attempt == kTries) throw;
            std::this_thread::sleep_for(std::chrono::milliseconds(50 << (attempt - 1)));
            reopen(conn);
            continue;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50 << (attempt - 1)));
    }
}

}  // namespace swaylab::registry
