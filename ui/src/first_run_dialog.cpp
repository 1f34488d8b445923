#include "swaylab/ui/first_run_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace swaylab {

FirstRunDialog::FirstRunDialog(QWidget* parent) : QDialog(parent) {
    setObjectName("firstRunDialog");
    setWindowTitle(tr("Welcome to SwayLab"));
    auto* intro = new QLabel(
        tr("<h3>Welcome to SwayLab</h3>"
           "<p>SwayLab keeps patients, visits and trials in a <b>study</b>: a folder holding the patient "
           "registry (<tt>study.sqlite</tt>) and one HDF5 file per trial. Choose a new, empty folder to "
           "create a study, or an existing study folder to open it.</p>"
           "<p>Studies can be backed up by copying the folder while SwayLab is closed.</p>"),
        this);
    intro->setWordWrap(true);
    folder_ = new QLineEdit(this);
    folder_->setObjectName("studyFolder");
    folder_->setAccessibleName(tr("Study folder"));
    folder_->setText(
        QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).filePath("SwayLab study"));
    auto* browse = new QPushButton(tr("&Browse…"), this);
    browse->setObjectName("browse");
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Study folder"), folder_->text());
        if (!d.isEmpty()) folder_->setText(d);
    });
    auto* row = new QHBoxLayout;
    row->addWidget(folder_, 1);
    row->addWidget(browse);
    auto* buttons = new QDialogButtonBox(this);
    auto* open = buttons->addButton(tr("&Create or open study"), QDialogButtonBox::AcceptRole);
    open->setObjectName("openStudy");
    buttons->addButton(QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &FirstRunDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(intro);
    lay->addLayout(row);
    lay->addWidget(buttons);
    resize(560, 260);
}

QString FirstRunDialog::studyDir() const {
    return result() == QDialog::Accepted ? QDir::cleanPath(folder_->text().trimmed()) : QString();
}

void FirstRunDialog::accept() {
    if (folder_->text().trimmed().isEmpty()) return;
    QDialog::accept();
}

}  // namespace swaylab
