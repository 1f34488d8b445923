#include "swaylab/ui/import_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "swaylab/ui/measure_text.h"

namespace swaylab {

namespace {
QComboBox* conditionBox(QWidget* parent) {
    auto* c = new QComboBox(parent);
    c->addItem(conditionLabel(QString()), QString());
    for (const QString& id : knownConditions()) c->addItem(conditionLabel(id), id);
    return c;
}
}  // namespace

ImportDialog::ImportDialog(const QStringList& files, const std::vector<Protocol>& protocols, QWidget* parent)
    : QDialog(parent), protocols_(protocols) {
    setObjectName("importDialog");
    setWindowTitle(tr("Import recordings"));
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(new QLabel(
        tr("The condition of each recording (used for the norms, the quotients and the trends):"), this));
    protocol_ = new QComboBox(this);
    protocol_->setObjectName("importProtocol");
    protocol_->addItem(tr("Conditions from a protocol…"));
    for (const Protocol& p : protocols_)
        if (!p.los) protocol_->addItem(p.name, p.id);
    connect(protocol_, &QComboBox::activated, this, [this](int i) {
        const QString id = protocol_->itemData(i).toString();
        for (const Protocol& p : protocols_)
            if (p.id == id) applyProtocol(p);
    });
    lay->addWidget(protocol_);
    table_ = new QTableWidget(static_cast<int>(files.size()), 2, this);
    table_->setObjectName("importFiles");
    table_->setHorizontalHeaderLabels({tr("File"), tr("Condition")});
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    for (int r = 0; r < files.size(); ++r) {
        auto* name = new QTableWidgetItem(QFileInfo(files[r]).fileName());
        name->setToolTip(files[r]);
        name->setFlags(name->flags() & ~Qt::ItemIsEditable);
        table_->setItem(r, 0, name);
        table_->setCellWidget(r, 1, conditionBox(table_));
    }
    lay->addWidget(table_, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    lay->addWidget(buttons);
    resize(640, 420);
}

QStringList ImportDialog::conditions() const {
    QStringList out;
    for (int r = 0; r < table_->rowCount(); ++r)
        out << static_cast<QComboBox*>(table_->cellWidget(r, 1))->currentData().toString();
    return out;
}

void ImportDialog::applyProtocol(const Protocol& p) {
    std::vector<QString> order;
    for (int rep = 0; rep < std::max(1, p.repetitions); ++rep)
        for (const auto& c : p.conditions) order.push_back(c.id);
    if (order.empty()) return;
    for (int r = 0; r < table_->rowCount(); ++r) {
        auto* box = static_cast<QComboBox*>(table_->cellWidget(r, 1));
        const QString id = order[static_cast<std::size_t>(r) % order.size()];
        const int i = box->findData(id);
        if (i >= 0) box->setCurrentIndex(i);
    }
}

}  // namespace swaylab
