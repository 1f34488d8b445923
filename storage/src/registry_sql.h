// Internal to swaylab_storage: the registry's SQL helpers, shared by the study's source files.
#pragma once

#include "swaylab/storage/study.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

namespace swaylab::registry {

// Prepares and runs one statement on the named connection; throws StorageError naming the statement
// and SQLite's message when it fails.
QSqlQuery exec(const QString& conn, const QString& sql, const QVariantList& args = {});

// A registry transaction: committed by commit(), which throws when SQLite could not write it (a full
// disk, a read-only or damaged file), so that nothing is reported done that is not stored; rolled
// back when it goes out of scope uncommitted.
class Transaction {
  public:
    Transaction(const QString& conn, const QString& studyDir)
        : db_(QSqlDatabase::database(conn)), dir_(studyDir) {
        if (!db_.transaction())
            throw StorageError((dir_ + "/study.sqlite: cannot start a transaction: " + db_.lastError().text())
                                   .toStdString());
    }
    ~Transaction() {
        if (!done_) db_.rollback();
    }
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit() {
        if (!db_.commit()) {
            const QString why = db_.lastError().text();
            db_.rollback();
            done_ = true;
            throw StorageError((dir_ + "/study.sqlite: the change could not be written (" + why +
                                "); nothing was stored. Is the disk full or the study read-only?")
                                   .toStdString());
        }
        done_ = true;
    }

  private:
    QSqlDatabase db_;
    QString dir_;
    bool done_ = false;
};

}  // namespace swaylab::registry
