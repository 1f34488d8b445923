#pragma once
// A throw-away PostgreSQL server for the tests: a cluster made with initdb in a temporary folder,
// run on 127.0.0.1 and a free port, stopped (and deleted) when this goes. PostgreSQL refuses to run
// as root, so as root (CI) initdb and postgres run as the unprivileged user `nobody` (setpriv).
// Trust authentication on the loopback address only; the superuser is `swaylab_test`.
//
// available() is false, with a reason, when the server binaries are not installed
// (postgresql-15; SWAYLAB_PG_BIN overrides the folder): the caller QSKIPs with that reason, and
// scripts/run-tests fails a skip when the binaries are there.
#include <unistd.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QThread>
#include <QUuid>

namespace swaylab::test {

class PgCluster {
  public:
    static QString binDir() {
        const QString env = qEnvironmentVariable("SWAYLAB_PG_BIN");
        return env.isEmpty() ? QStringLiteral("/usr/lib/postgresql/15/bin") : env;
    }
    /// Why no server can be started here; empty when one can.
    static QString unavailableReason() {
        if (!QFile::exists(binDir() + "/initdb") || !QFile::exists(binDir() + "/postgres"))
            return "PostgreSQL 15's server binaries are not in " + binDir() +
                   " (Debian package postgresql-15, in scripts/debian-packages.txt)";
        if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QPSQL")))
            return QStringLiteral("Qt's PostgreSQL driver QPSQL is missing (Debian package libqt6sql6-psql)");
        return {};
    }

    PgCluster() {
        if (!unavailableReason().isEmpty()) return;
        if (!tmp_.isValid()) {
            error_ = QStringLiteral("cannot make a temporary folder");
            return;
        }
        data_ = tmp_.path() + "/data";
        if (::geteuid() == 0) {
            const passwd* nobody = ::getpwnam("nobody");
            if (!nobody) {
                error_ = QStringLiteral("running as root and there is no user 'nobody' to run postgres as");
                return;
            }
            uid_ = nobody->pw_uid;
            gid_ = nobody->pw_gid;
            if (::chown(QFile::encodeName(tmp_.path()).constData(), uid_, gid_) != 0) {
                error_ = "cannot give " + tmp_.path() + " to nobody";
                return;
            }
        }
        QString out;
        if (!run(binDir() + "/initdb",
                 {"-D", data_, "-U", "swaylab_test", "--auth=trust", "-E", "UTF8", "--locale=C", "--no-sync"},
                 &out)) {
            error_ = "initdb failed: " + out;
            return;
        }
        port_ = freePort();
        start();
    }
    ~PgCluster() {
        stop();
        for (const QString& c : connections_) QSqlDatabase::removeDatabase(c);
    }
    PgCluster(const PgCluster&) = delete;
    PgCluster& operator=(const PgCluster&) = delete;

    /// Empty when the server runs; else what went wrong (with the server's log).
    QString error() const { return error_; }
    int port() const { return port_; }
    bool running() const { return server_.state() == QProcess::Running; }

    /// Starts the server (again, on the same port) and waits until it accepts connections.
    bool start() {
        if (running()) return true;
        server_.setProcessChannelMode(QProcess::MergedChannels);
        server_.setStandardOutputFile(tmp_.path() + "/server.log", QIODevice::Append);
        const QStringList args{"-D", data_,
                               "-p", QString::number(port_),
                               "-k", tmp_.path(),
                               "-c", "listen_addresses=127.0.0.1",
                               "-c", "fsync=off",
                               "-c", "max_connections=200",
                               "-c", "max_pred_locks_per_transaction=256"};
        setCommand(server_, binDir() + "/postgres", args);
        server_.start();
        if (!server_.waitForStarted(10000)) {
            error_ = "postgres did not start: " + server_.errorString();
            return false;
        }
        for (int i = 0; i < 300; ++i) {
            QProcess ready;
            ready.start(binDir() + "/pg_isready", {"-q", "-h", "127.0.0.1", "-p", QString::number(port_)});
            ready.waitForFinished(5000);
            if (ready.exitCode() == 0) {
                error_.clear();
                for (const QString& c : connections_) QSqlDatabase::database(c, false).close();
                return true;
            }
            if (server_.state() != QProcess::Running) break;
            QThread::msleep(50);
        }
        QFile log(tmp_.path() + "/server.log");
        log.open(QIODevice::ReadOnly);
        error_ = "the server did not become ready: " + QString::fromUtf8(log.readAll().right(2000));
        return false;
    }
    /// A fast shutdown (SIGINT): connections are cut, as when a server goes down.
    void stop() {
        if (!running()) return;
        ::kill(static_cast<pid_t>(server_.processId()), SIGINT);
        if (!server_.waitForFinished(30000)) {
            server_.kill();
            server_.waitForFinished(5000);
        }
    }

    /// A new, empty database; its name.
    QString createDatabase(const QString& prefix = QStringLiteral("study")) {
        const QString name = prefix + "_" + QUuid::createUuid().toString(QUuid::Id128).left(12);
        QSqlQuery q(admin());
        if (!q.exec("CREATE DATABASE " + name)) error_ = q.lastError().text();
        return name;
    }
    /// An SQL statement as the superuser on database `db` (a role, a grant); false with error().
    bool execute(const QString& sql, const QString& db = QStringLiteral("postgres")) {
        QSqlQuery q(connection(db));
        if (q.exec(sql)) return true;
        error_ = sql + ": " + q.lastError().text();
        return false;
    }
    /// A login role (no password: trust on 127.0.0.1) member of `group`, made once per cluster.
    bool createRole(const QString& role, const QString& group) {
        return execute(
            QStringLiteral("DO $$ BEGIN IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = '%1') THEN "
                           "CREATE ROLE %1 LOGIN IN ROLE %2; END IF; END $$")
                .arg(role, group));
    }
    /// The registry URL of database `db` for user `user` (the superuser by default).
    QString url(const QString& db, const QString& user = QStringLiteral("swaylab_test")) const {
        return QStringLiteral("postgresql://%1@127.0.0.1:%2/%3").arg(user).arg(port_).arg(db);
    }
    QSqlDatabase connection(const QString& db) {
        const QString name = "pgcluster-" + QString::number(port_) + "-" + db;
        if (!QSqlDatabase::contains(name)) {
            QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
            c.setHostName(QStringLiteral("127.0.0.1"));
            c.setPort(port_);
            c.setUserName(QStringLiteral("swaylab_test"));
            c.setDatabaseName(db);
            connections_ << name;
        }
        QSqlDatabase c = QSqlDatabase::database(name, false);
        if (!c.isOpen()) c.open();
        return c;
    }

  private:
    QSqlDatabase admin() { return connection(QStringLiteral("postgres")); }
    void setCommand(QProcess& p, const QString& program, const QStringList& args) const {
        if (uid_ == 0) {
            p.setProgram(program);
            p.setArguments(args);
            return;
        }
        p.setProgram(QStringLiteral("setpriv"));
        p.setArguments(QStringList{"--reuid=" + QString::number(uid_), "--regid=" + QString::number(gid_),
                                   "--clear-groups", "--", program} +
                       args);
    }
    bool run(const QString& program, const QStringList& args, QString* out) const {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        setCommand(p, program, args);
        p.start();
        p.waitForFinished(120000);
        *out = QString::fromLocal8Bit(p.readAll()).right(2000);
        return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    }
    static int freePort() {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t n = sizeof a;
        int port = 0;
        if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
            ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0)
            port = ntohs(a.sin_port);
        ::close(fd);
        return port;
    }

    QTemporaryDir tmp_;
    QString data_, error_;
    int port_ = 0;
    uid_t uid_ = 0;
    gid_t gid_ = 0;
    QProcess server_;
    QStringList connections_;
};

}  // namespace swaylab::test
