#pragma once
// Before recordings are imported: the files by name, each with its condition — chosen per file, or
// taken in order from a protocol's conditions (e.g. an mCTSIB's four, three times). A file left
// without a condition is imported as such and kept out of norms, quotients and trends.
#include <QDialog>
#include <QStringList>
#include <vector>

#include "swaylab/ui/protocol.h"

class QComboBox;
class QTableWidget;

namespace swaylab {

class ImportDialog : public QDialog {
    Q_OBJECT
  public:
    ImportDialog(const QStringList& files, const std::vector<Protocol>& protocols, QWidget* parent = nullptr);
    /// One condition id per file ("" for none).
    QStringList conditions() const;
    /// Fills the conditions in order from a protocol's steps (its conditions × repetitions).
    void applyProtocol(const Protocol& p);
    QTableWidget* table() const { return table_; }

  private:
    QTableWidget* table_;
    QComboBox* protocol_;
    std::vector<Protocol> protocols_;
};

}  // namespace swaylab
