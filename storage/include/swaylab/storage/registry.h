#pragma once
// Where a study's registry is: <study>/study.sqlite (one workstation), or a PostgreSQL server named
// in <study>/registry.conf (a clinic network: several workstations on one study folder on shared
// storage). registry.conf holds the server, the database, the default role and the TLS mode, never
// a password: libpq finds that itself (~/.pgpass, PGPASSFILE, a service file) or the GUI asks.
#include <QString>
#include <optional>

namespace swaylab {

struct RegistryServer {
    QString host = QStringLiteral("localhost");
    int port = 5432;
    QString database;
    QString user;  // the default role; PGUSER or a sign-in replaces it
    QString sslmode =
        QStringLiteral("prefer");  // libpq's: disable|allow|prefer|require|verify-ca|verify-full

    /// Parses postgresql://USER@HOST:PORT/DB[?sslmode=MODE]; throws StorageError saying what is wrong
    /// (a password in the URL is refused: it belongs in ~/.pgpass).
    static RegistryServer fromUrl(const QString& url);
    /// postgresql://USER@HOST:PORT/DB?sslmode=MODE
    QString url() const;
    /// "PostgreSQL server HOST:PORT, database DB": how messages name the registry.
    QString describe() const;
};

/// The server of the study at `dir` (its registry.conf), or nullopt for an SQLite registry. Throws
/// StorageError naming the file and the line of a bad registry.conf.
std::optional<RegistryServer> readRegistryConf(const QString& dir);
/// Writes <dir>/registry.conf (mode 0600) atomically.
void writeRegistryConf(const QString& dir, const RegistryServer& server);

/// This workstation's name in audit entries, journals and locks: SWAYLAB_WORKSTATION, else the host
/// name, reduced to letters, digits, '.', '-' and '_'.
QString workstationId();

/// Silences the Qt SQL drivers' own warnings on stderr (a statement freed in an aborted
/// transaction, "database not open" while a server is down): every failure they describe is
/// already an exception with a one-line message naming the registry. Other messages pass on.
void quietRegistryDriverWarnings();

}  // namespace swaylab
