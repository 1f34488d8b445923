#pragma once
// Settings (QSettings): devices (plate geometry and origin, load-cell axis signs, serial port),
// analysis (preset, ellipse, COM method), display units, the report's clinic header and examiner,
// and the language (English, Italiano; applied at the next start).
#include <QDialog>

#include "swaylab/core/conventions.h"
#include "swaylab/core/types.h"
#include "swaylab/devices/device_settings.h"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPlainTextEdit;
class QCheckBox;

namespace swaylab {

struct AppSettings {
    PlateGeometry plate;                    // [m]
    bool flip_ap = false, flip_ml = false;  // load-cell boards mounted the other way round
    QString serialPort = QStringLiteral("/dev/ttyUSB0");
    /// The study's settings of the serial device (Study::deviceSettings("serial")): what a
    /// version-1 device cannot declare. Not in QSettings: the main window loads and saves them.
    DeviceSettings serialDevice;
    QString preset = QStringLiteral("bds");
    QString ellipse = QStringLiteral("prediction");
    QString comMethod = QStringLiteral("ip_filter");
    QString anthropometry = QStringLiteral("breniere");
    QString forceOffset = QStringLiteral("mean");  // --force-offset
    bool cm = true;
    QString clinic = QStringLiteral("SwayLab posturography");
    QString examiner;
    QString language = QStringLiteral("en");
    bool speak = false;
    static AppSettings load();
    void save() const;
    /// The analysis conventions these settings choose (preset, then the overrides).
    Conventions conventions() const;
};

class SettingsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit SettingsDialog(const AppSettings& s, QWidget* parent = nullptr);
    AppSettings settings() const;

  private:
    AppSettings initial_;
    QDoubleSpinBox *len_, *wid_, *oap_, *oml_, *odown_, *cellsAp_, *cellsMl_, *imuHeight_;
    QCheckBox *flipAp_, *flipMl_, *speak_;
    QLineEdit *port_, *examiner_;
    QComboBox *preset_, *ellipse_, *com_, *anthropometry_, *forceOffset_, *units_, *language_;
    QPlainTextEdit* clinic_;
};

}  // namespace swaylab
