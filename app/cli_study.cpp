// swaylab-cli study: where a study's registry is (study info), a new study with its registry on a
// PostgreSQL server (study init), and an SQLite registry moved to one (study migrate).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>

#include "cli_args.h"
#include "cli_commands.h"
#include "cli_common.h"
#include "swaylab/storage/registry.h"
#include "swaylab/storage/study.h"

namespace swaylab::cli {

int cmdStudy(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts(
            "Usage: swaylab-cli study init    --study DIR --registry "
            "postgresql://USER@HOST:PORT/DB[?sslmode=M]\n"
            "       swaylab-cli study migrate --study DIR --to postgresql://USER@HOST:PORT/DB[?sslmode=M]\n"
            "       swaylab-cli study info    --study DIR [--json]\n"
            "init: a new study whose registry is on a PostgreSQL server (the database must exist and be\n"
            "empty): creates the schema and the roles swaylab_examiner (record, review) and swaylab_admin\n"
            "(delete, restore, migrate), and writes DIR/registry.conf (0600: server, database, default\n"
            "user, TLS mode; never a password: libpq reads ~/.pgpass, PGPASSFILE or a service file).\n"
            "Trial files stay in DIR/trials on the clinic's shared storage.\n"
            "migrate: copies the study's SQLite registry (patients, visits, trials, reviews, audit) to an\n"
            "empty database on the server, checks every table's count, and switches the study over;\n"
            "study.sqlite is kept as study.sqlite.migrated-<UTC time>. Stop the other workstations first.\n"
            "info: where the registry is, its schema version, what it holds, the workstations seen.\n"
            "PGUSER replaces the default user; sslmode is libpq's (default prefer).");
        return 0;
    }
    const auto p = parse("study", args, {{"study", true}, {"registry", true}, {"to", true}, {"json", false}});
    const auto dir = p.get("study");
    if (!dir) throw UsageError("study: --study DIR is required");
    if (p.positional.size() != 1) throw UsageError("study: expected init, migrate or info");
    const std::string verb = p.positional[0];
    const QString d = QString::fromStdString(*dir);
    auto server = [&](const char* option) {
        const auto url = p.get(option);
        if (!url)
            throw UsageError("study " + verb + ": --" + option +
                             " postgresql://USER@HOST:PORT/DB is required");
        try {
            return RegistryServer::fromUrl(QString::fromStdString(*url));
        } catch (const StorageError& e) {
            throw UsageError(std::string("study ") + verb + ": " + e.what());
        }
    };
    if (verb == "init") {
        const RegistryServer s = server("registry");
        Study::initOnServer(d, s);
        std::printf("study %s: registry created on %s (schema %d)\n", printable(d).c_str(),
                    printable(s.describe()).c_str(), kRegistrySchemaVersion);
        return 0;
    }
    if (verb == "migrate") {
        const RegistryServer s = server("to");
        const auto counts = Study::migrateToServer(d, s);
        QStringList said;
        for (const auto& [table, n] : counts) said << QStringLiteral("%1 %2").arg(n).arg(table);
        std::printf("study %s: registry moved to %s (%s); the old file is kept as study.sqlite.migrated-*\n",
                    printable(d).c_str(), printable(s.describe()).c_str(),
                    printable(said.join(", ")).c_str());
        return 0;
    }
    if (verb != "info") throw UsageError("study: expected init, migrate or info, not '" + verb + "'");
    const auto opened = openStudy(d);
    const RegistryInfo r = opened->info();
    if (p.has("json")) {
        QJsonObject o{{"study", opened->dir()},
                      {"engine", r.engine},
                      {"registry", r.location},
                      {"schema_version", r.schema_version},
                      {"patients", r.patients},
                      {"trials", r.trials},
                      {"audit_entries", r.audit_entries},
                      {"workstations", QJsonArray::fromStringList(r.workstations)},
                      {"this_workstation", opened->workstation()},
                      {"can_delete", r.can_delete}};
        if (!r.url.isEmpty()) o["url"] = r.url;
        if (!r.role.isEmpty()) o["role"] = r.role;
        std::fputs(QJsonDocument(o).toJson().constData(), stdout);
        return 0;
    }
    std::printf("study:         %s\nregistry:      %s (%s)\n", printable(opened->dir()).c_str(),
                printable(r.location).c_str(), r.engine.toUtf8().constData());
    if (!r.url.isEmpty()) std::printf("url:           %s\n", printable(r.url).c_str());
    std::printf("schema:        %d\npatients:      %lld\ntrials:        %lld\naudit entries: %lld\n",
                r.schema_version, static_cast<long long>(r.patients), static_cast<long long>(r.trials),
                static_cast<long long>(r.audit_entries));
    std::printf("workstations:  %s (this one: %s)\n",
                r.workstations.isEmpty() ? "none yet" : printable(r.workstations.join(", ")).c_str(),
                printable(opened->workstation()).c_str());
    if (!r.role.isEmpty())
        std::printf("signed in as:  %s (%s)\n", printable(r.role).c_str(),
                    r.can_delete ? "may delete and restore" : "records and reviews; may not delete");
    return 0;
}

}  // namespace swaylab::cli
