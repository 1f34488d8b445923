#pragma once
// Shown when SwayLab starts without --study and without a last study: explains what a study is
// and lets the user create one or open one.
#include <QDialog>

class QLineEdit;

namespace swaylab {

class FirstRunDialog : public QDialog {
    Q_OBJECT
  public:
    explicit FirstRunDialog(QWidget* parent = nullptr);
    /// The folder chosen (empty when the dialog was closed without one).
    QString studyDir() const;
    QLineEdit* folderField() const { return folder_; }

  public slots:
    void accept() override;

  private:
    QLineEdit* folder_;
};

}  // namespace swaylab
