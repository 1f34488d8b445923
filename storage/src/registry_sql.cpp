#include "registry_sql.h"

#include "swaylab/storage/atomic_file.h"
#include "swaylab/storage/registry.h"

#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QMap>
#include <QRegularExpression>
#include <QSet>
#include <QSqlDriver>
#include <QUrl>
#include <QUrlQuery>
#include <cstdio>
#include <mutex>

namespace swaylab {

namespace {
const QStringList kSslModes{"disable", "allow", "prefer", "require", "verify-ca", "verify-full"};
}

RegistryServer RegistryServer::fromUrl(const QString& text) {
    const QUrl u(text, QUrl::StrictMode);
    auto bad = [&](const QString& why) {
        return StorageError(("registry '" + text.left(200) + "': " + why +
                             " (expected postgresql://USER@HOST:PORT/DB, e.g. "
                             "postgresql://swaylab@db.clinic.local:5432/balance)")
                                .toStdString());
    };
    if (!u.isValid()) throw bad(QStringLiteral("not a URL"));
    if (u.scheme() != QLatin1String("postgresql") && u.scheme() != QLatin1String("postgres"))
        throw bad("the scheme is '" + u.scheme() + "', not postgresql");
    if (!u.password().isEmpty())
        throw bad(QStringLiteral(
            "a password does not go in the URL (it would be stored in registry.conf): put it in "
            "~/.pgpass or PGPASSFILE, or let the GUI ask for it"));
    RegistryServer s;
    if (!u.host().isEmpty()) s.host = u.host();
    s.port = u.port(5432);
    s.user = u.userName();
    s.database = u.path().mid(1);
    if (s.database.isEmpty() || s.database.contains('/')) throw bad(QStringLiteral("no database name"));
    const QUrlQuery q(u);
    for (const auto& [key, value] : q.queryItems()) {
        if (key != QLatin1String("sslmode")) throw bad("unknown parameter '" + key + "' (only sslmode)");
        if (!kSslModes.contains(value))
            throw bad("sslmode '" + value + "' is not one of " + kSslModes.join(", "));
        s.sslmode = value;
    }
    return s;
}

QString RegistryServer::url() const {
    return QStringLiteral("postgresql://%1%2:%3/%4?sslmode=%5")
        .arg(user.isEmpty() ? QString() : user + "@", host)
        .arg(port)
        .arg(database, sslmode);
}

QString RegistryServer::describe() const {
    return QStringLiteral("PostgreSQL server %1:%2, database %3").arg(host).arg(port).arg(database);
}

std::optional<RegistryServer> readRegistryConf(const QString& dir) {
    const QString path = QDir(dir).filePath(QStringLiteral("registry.conf"));
    QFile f(path);
    if (!f.exists()) return std::nullopt;
    if (!f.open(QIODevice::ReadOnly))
        throw StorageError((path + ": cannot read the registry settings: " + f.errorString()).toStdString());
    RegistryServer s;
    int lineNo = 0;
    while (!f.atEnd()) {
        ++lineNo;
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith('#')) continue;
        const qsizetype eq = line.indexOf('=');
        auto bad = [&](const QString& why) {
            return StorageError(QStringLiteral("%1:%2: %3").arg(path).arg(lineNo).arg(why).toStdString());
        };
        if (eq <= 0)
            throw bad(QStringLiteral("expected key=value (engine, host, port, database, user, sslmode)"));
        const QString key = line.left(eq).trimmed(), value = line.mid(eq + 1).trimmed();
        if (key == QLatin1String("engine")) {
            if (value != QLatin1String("postgresql"))
                throw bad("engine '" + value +
                          "' is not postgresql (an SQLite registry has no registry.conf)");
        } else if (key == QLatin1String("host")) {
            s.host = value;
        } else if (key == QLatin1String("port")) {
            bool ok = false;
            s.port = value.toInt(&ok);
            if (!ok || s.port <= 0 || s.port > 65535) throw bad("port '" + value + "' is not 1–65535");
        } else if (key == QLatin1String("database")) {
            s.database = value;
        } else if (key == QLatin1String("user")) {
            s.user = value;
        } else if (key == QLatin1String("sslmode")) {
            if (!kSslModes.contains(value))
                throw bad("sslmode '" + value + "' is not one of " + kSslModes.join(", "));
            s.sslmode = value;
        } else if (key == QLatin1String("password")) {
            throw bad(QStringLiteral("a password is never kept here: put it in ~/.pgpass or PGPASSFILE"));
        } else {
            throw bad("unknown key '" + key + "'");
        }
    }
    if (s.database.isEmpty())
        throw StorageError(
            (path + ": no database= line (the server's database of this study)").toStdString());
    return s;
}

void writeRegistryConf(const QString& dir, const RegistryServer& s) {
    const QString text =
        QStringLiteral(
            "# The registry of this study is on a PostgreSQL server (swaylab-cli study info).\n"
            "# Never a password here: libpq reads ~/.pgpass, PGPASSFILE or a service file,\n"
            "# or the GUI asks. PGUSER or the GUI's sign-in replaces the default user.\n"
            "engine=postgresql\nhost=%1\nport=%2\ndatabase=%3\nuser=%4\nsslmode=%5\n")
            .arg(s.host)
            .arg(s.port)
            .arg(s.database, s.user, s.sslmode);
    const QString path = QDir(dir).filePath(QStringLiteral("registry.conf"));
    writeFileAtomically(path.toStdString(), text.toStdString());
    ::chmod(QFile::encodeName(path).constData(), 0600);
}

QString workstationId() {
    QString w = qEnvironmentVariable("SWAYLAB_WORKSTATION");
    if (w.isEmpty()) {
        char host[256] = {};
        if (::gethostname(host, sizeof host - 1) == 0) w = QString::fromLocal8Bit(host);
    }
    static const QRegularExpression other(QStringLiteral("[^A-Za-z0-9._-]"));
    w.replace(other, QStringLiteral("_"));
    w = w.left(64);
    if (w.isEmpty() || w.startsWith('.')) w.prepend(QStringLiteral("ws"));
    return w;
}

namespace {
QtMessageHandler previousHandler = nullptr;
void dropDriverNoise(QtMsgType type, const QMessageLogContext& ctx, const QString& text) {
    if (type == QtWarningMsg && (text.startsWith(QLatin1String("Unable to free statement")) ||
                                 text.startsWith(QLatin1String("QPSQLDriver::")) ||
                                 text.startsWith(QLatin1String("QSqlQuery::prepare: database not open")) ||
                                 text.startsWith(QLatin1String("QSqlQuery::exec: database not open"))))
        return;
    if (previousHandler)
        previousHandler(type, ctx, text);
    else
        std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, ctx, text)));
}
}  // namespace

void quietRegistryDriverWarnings() {
    static std::once_flag once;
    std::call_once(once, [] { previousHandler = qInstallMessageHandler(dropDriverNoise); });
}

namespace registry {

namespace {
std::mutex mapMutex;
QMap<QString, QString>& descriptions() {
    static QMap<QString, QString> m;
    return m;
}
QSet<QString>& inTransaction() {
    static QSet<QString> s;
    return s;
}
QString oneLine(const QSqlError& e) {
    QString t = e.text().simplified();
    return t.isEmpty() ? QStringLiteral("the connection closed without a reason") : t;
}
// Whether the server still answers on this connection (an SQLSTATE is an answer: an aborted
// transaction refuses the probe, but the connection is there).
bool answers(const QSqlDatabase& db) {
    if (!db.isOpen()) return false;
    QSqlQuery p(db);
    if (p.exec(QStringLiteral("SELECT 1"))) return true;
    return !p.lastError().nativeErrorCode().isEmpty();
}
}  // namespace

bool isServer(const QString& conn) {
    return QSqlDatabase::database(conn, false).driverName() == QLatin1String("QPSQL");
}

void setDescription(const QString& conn, const QString& text) {
    std::lock_guard g(mapMutex);
    if (text.isEmpty())
        descriptions().remove(conn), inTransaction().remove(conn);
    else
        descriptions()[conn] = text;
}

QString description(const QString& conn) {
    std::lock_guard g(mapMutex);
    return descriptions().value(conn, conn);
}

bool reopen(const QString& conn) {
    QSqlDatabase db = QSqlDatabase::database(conn, false);
    db.close();
    return db.open();
}

QSqlQuery exec(const QString& conn, const QString& sql, const QVariantList& args) {
    QSqlDatabase db = QSqlDatabase::database(conn, false);
    for (int attempt = 0;; ++attempt) {
        QSqlQuery q(db);
        // Without parameters, a plain statement: PostgreSQL prepares only queries and changes of
        // rows (not SET, GRANT, DO or DDL).
        if (args.isEmpty()) {
            if (q.exec(sql)) return q;
        } else if (q.prepare(sql)) {
            for (const auto& a : args) q.addBindValue(a);
            if (q.exec()) return q;
        }
        const QSqlError err = q.lastError();
        const QString where = description(conn);
        if (!isServer(conn))
            throw StorageError(("registry: " + sql.left(200) + ": " + oneLine(err)).toStdString());
        const QString state = err.nativeErrorCode();
        if (state == QLatin1String("40001") || state == QLatin1String("40P01"))
            throw SerializationFailure((where + ": " + oneLine(err)).toStdString());
        if (state.isEmpty() && !answers(db)) {
            bool inTx;
            {
                std::lock_guard g(mapMutex);
                inTx = inTransaction().contains(conn);
            }
            if (attempt == 0 && !inTx && reopen(conn)) continue;  // a read, on a new connection
            throw ConnectionLost(
                (where + ": the server is unreachable (" + oneLine(err) + ")").toStdString());
        }
        if (state == QLatin1String("42501"))  // insufficient_privilege
            throw StorageError((where + ": the role " + db.userName() + " may not do this (" + oneLine(err) +
                                "); deleting, restoring and migrating need swaylab_admin")
                                   .toStdString());
        throw StorageError((where + ": " + oneLine(err)).toStdString());
    }
}

QString ddl(const QString& conn, QString sql) {
    const bool pg = isServer(conn);
    sql.replace(QLatin1String("{pk}"),
                pg ? QLatin1String("BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY")
                   : QLatin1String("INTEGER PRIMARY KEY AUTOINCREMENT"));
    sql.replace(QLatin1String("{real}"), pg ? QLatin1String("DOUBLE PRECISION") : QLatin1String("REAL"));
    sql.replace(QLatin1String("{bigint}"), pg ? QLatin1String("BIGINT") : QLatin1String("INTEGER"));
    return sql;
}

Transaction::Transaction(const QString& conn, Isolation isolation) : conn_(conn) {
    QSqlDatabase db = QSqlDatabase::database(conn_, false);
    if (!db.transaction()) {
        const QString why = oneLine(db.lastError());
        if (isServer(conn_) && !answers(db))
            throw ConnectionLost(
                (description(conn_) + ": the server is unreachable (" + why + ")").toStdString());
        throw StorageError((description(conn_) + ": cannot start a transaction: " + why).toStdString());
    }
    {
        std::lock_guard g(mapMutex);
        inTransaction().insert(conn_);
    }
    if (isServer(conn_)) {
        try {
            exec(conn_, isolation == Isolation::Serializable
                            ? QStringLiteral("SET TRANSACTION ISOLATION LEVEL SERIALIZABLE")
                            : QStringLiteral("SET TRANSACTION ISOLATION LEVEL READ COMMITTED"));
        } catch (...) {
            db.rollback();
            std::lock_guard g(mapMutex);
            inTransaction().remove(conn_);
            throw;
        }
    }
}

Transaction::~Transaction() {
    if (!done_) QSqlDatabase::database(conn_, false).rollback();
    std::lock_guard g(mapMutex);
    inTransaction().remove(conn_);
}

void Transaction::commit() {
    QSqlDatabase db = QSqlDatabase::database(conn_, false);
    if (db.commit()) {
        done_ = true;
        return;
    }
    const QSqlError err = db.lastError();
    const QString why = oneLine(err);
    db.rollback();
    done_ = true;
    const QString where = description(conn_);
    if (!isServer(conn_))
        throw StorageError((where + ": the change could not be written (" + why +
                            "); nothing was stored. Is the disk full or the study read-only?")
                               .toStdString());
    const QString state = err.nativeErrorCode();
    if (state == QLatin1String("40001") || state == QLatin1String("40P01"))
        throw SerializationFailure((where + ": " + why).toStdString());
    if (state.isEmpty() && !answers(db))
        throw ServerUnreachableError((where + ": the connection was lost while committing (" + why +
                                      "): whether the change was stored is unknown; look before repeating it")
                                         .toStdString());
    throw StorageError(
        (where + ": the change could not be committed (" + why + "); nothing was stored").toStdString());
}

}  // namespace registry
}  // namespace swaylab
