#include "registry_sql.h"

#include <QSqlError>

namespace swaylab::registry {

QSqlQuery exec(const QString& conn, const QString& sql, const QVariantList& args) {
    QSqlQuery q(QSqlDatabase::database(conn));
    if (!q.prepare(sql)) throw StorageError(("registry: " + sql + ": " + q.lastError().text()).toStdString());
    for (const auto& a : args) q.addBindValue(a);
    if (!q.exec()) throw StorageError(("registry: " + q.lastError().text()).toStdString());
    return q;
}

}  // namespace swaylab::registry
