#include "swaylab/ui/settings_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSettings>
#include <QTabWidget>
#include <QVBoxLayout>
#include <utility>
#include <vector>

namespace swaylab {

AppSettings AppSettings::load() {
    QSettings q;
    AppSettings s;
    s.plate.length_ap = q.value("plate/length_m", s.plate.length_ap).toDouble();
    s.plate.width_ml = q.value("plate/width_m", s.plate.width_ml).toDouble();
    s.plate.surface_from_origin_ap = q.value("plate/origin_ap_m", 0.0).toDouble();
    s.plate.surface_from_origin_ml = q.value("plate/origin_ml_m", 0.0).toDouble();
    s.plate.surface_from_origin_down = q.value("plate/origin_down_m", 0.0).toDouble();
    s.flip_ap = q.value("plate/flip_ap", false).toBool();
    s.flip_ml = q.value("plate/flip_ml", false).toBool();
    s.serialPort = q.value("devices/serialPort", s.serialPort).toString();
    s.preset = q.value("analysis/preset", s.preset).toString();
    s.ellipse = q.value("analysis/ellipse", s.ellipse).toString();
    s.comMethod = q.value("analysis/com_method", s.comMethod).toString();
    s.anthropometry = q.value("analysis/anthropometry", s.anthropometry).toString();
    s.forceOffset = q.value("analysis/force_offset", s.forceOffset).toString();
    s.cm = q.value("display/units", "cm").toString() == "cm";
    s.clinic = q.value("report/clinic", s.clinic).toString();
    s.examiner = q.value("examiner", s.examiner).toString();
    s.language = q.value("language", s.language).toString();
    s.speak = q.value("speakInstructions", false).toBool();
    return s;
}

void AppSettings::save() const {
    QSettings q;
    q.setValue("plate/length_m", plate.length_ap);
    q.setValue("plate/width_m", plate.width_ml);
    q.setValue("plate/origin_ap_m", plate.surface_from_origin_ap);
    q.setValue("plate/origin_ml_m", plate.surface_from_origin_ml);
    q.setValue("plate/origin_down_m", plate.surface_from_origin_down);
    q.setValue("plate/flip_ap", flip_ap);
    q.setValue("plate/flip_ml", flip_ml);
    q.setValue("devices/serialPort", serialPort);
    q.setValue("analysis/preset", preset);
    q.setValue("analysis/ellipse", ellipse);
    q.setValue("analysis/com_method", comMethod);
    q.setValue("analysis/anthropometry", anthropometry);
    q.setValue("analysis/force_offset", forceOffset);
    q.setValue("display/units", cm ? "cm" : "mm");
    q.setValue("report/clinic", clinic);
    q.setValue("examiner", examiner);
    q.setValue("language", language);
    q.setValue("speakInstructions", speak);
}

Conventions AppSettings::conventions() const {
    Conventions c = Conventions::fromPreset(preset.toStdString());
    c.set("ellipse", ellipse.toStdString());
    c.set("com-method", comMethod.toStdString());
    c.set("anthropometry", anthropometry.toStdString());
    c.set("force-offset", forceOffset.toStdString());
    return c;
}

SettingsDialog::SettingsDialog(const AppSettings& s, QWidget* parent) : QDialog(parent), initial_(s) {
    setObjectName("settingsDialog");
    setWindowTitle(tr("Settings"));
    auto mm = [this](const char* name, double v, double lo, double hi, const QString& acc) {
        auto* b = new QDoubleSpinBox(this);
        b->setObjectName(QString::fromLatin1(name));
        b->setAccessibleName(acc);
        b->setRange(lo, hi);
        b->setDecimals(1);
        b->setSuffix(QStringLiteral(" mm"));
        b->setValue(v * 1000.0);
        return b;
    };
    len_ = mm("plateLength", s.plate.length_ap, 100, 2000, tr("Plate length (AP)"));
    wid_ = mm("plateWidth", s.plate.width_ml, 100, 2000, tr("Plate width (ML)"));
    oap_ = mm("originAp", s.plate.surface_from_origin_ap, -500, 500, tr("Origin offset AP"));
    oml_ = mm("originMl", s.plate.surface_from_origin_ml, -500, 500, tr("Origin offset ML"));
    odown_ = mm("originDown", s.plate.surface_from_origin_down, -200, 200, tr("Origin offset down"));
    flipAp_ = new QCheckBox(tr("Reverse the AP axis (board turned round)"), this);
    flipAp_->setChecked(s.flip_ap);
    flipMl_ = new QCheckBox(tr("Reverse the ML axis"), this);
    flipMl_->setChecked(s.flip_ml);
    // 0: not set (the Balance Board's distances; 0.53 × the patient's height).
    cellsAp_ = mm("cellsAp", s.serialDevice.cells_ap_m.value_or(0), 0, 2000, tr("Load cells front to back"));
    cellsMl_ = mm("cellsMl", s.serialDevice.cells_ml_m.value_or(0), 0, 2000, tr("Load cells left to right"));
    imuHeight_ =
        mm("imuHeight", s.serialDevice.imu_height_m.value_or(0), 0, 2500, tr("IMU height above the ankle"));
    for (QDoubleSpinBox* b : {cellsAp_, cellsMl_, imuHeight_}) b->setSpecialValueText(tr("not set"));
    port_ = new QLineEdit(s.serialPort, this);
    port_->setObjectName("serialPort");
    port_->setAccessibleName(tr("Serial port"));
    auto* dev = new QWidget(this);
    auto* df = new QFormLayout(dev);
    df->addRow(tr("Plate length (AP):"), len_);
    df->addRow(tr("Plate width (ML):"), wid_);
    df->addRow(tr("Surface centre from the transducer origin, AP:"), oap_);
    df->addRow(tr("… ML:"), oml_);
    df->addRow(tr("… down (negative: origin below the surface):"), odown_);
    df->addRow(flipAp_);
    df->addRow(flipMl_);
    df->addRow(tr("Serial port:"), port_);
    auto* serialNote =
        new QLabel(tr("Serial device of this study, where the device does not declare them itself (protocol "
                      "version 1):"),
                   this);
    serialNote->setWordWrap(true);
    df->addRow(serialNote);
    df->addRow(tr("Load cells, front to back:"), cellsAp_);
    df->addRow(tr("Load cells, left to right:"), cellsMl_);
    df->addRow(tr("IMU height above the ankle:"), imuHeight_);

    // A choice box: (label, value) items, the current one chosen by value (the first if unknown).
    auto choice = [this](const char* name, const QString& accessible,
                         const std::vector<std::pair<QString, QString>>& items, const QString& current) {
        auto* b = new QComboBox(this);
        b->setObjectName(QString::fromLatin1(name));
        b->setAccessibleName(accessible);
        for (const auto& [label, value] : items) b->addItem(label, value);
        b->setCurrentIndex(std::max(0, b->findData(current)));
        return b;
    };
    std::vector<std::pair<QString, QString>> presets, methods;
    for (const auto& p : Conventions::presetNames())
        presets.emplace_back(QString::fromStdString(p), QString::fromStdString(p));
    for (const char* m : {"ip_filter", "zero_point", "instantaneous", "lowpass", "imu"})
        methods.emplace_back(QString::fromLatin1(m), QString::fromLatin1(m));
    preset_ = choice("preset", tr("Analysis preset"), presets, s.preset);
    ellipse_ = choice("ellipse", tr("Ellipse"),
                      {{tr("prediction (BDS norms)"), "prediction"},
                       {tr("confidence (Prieto 1996)"), "confidence"},
                       {tr("χ²"), "chi2"}},
                      s.ellipse);
    com_ = choice("comMethod", tr("COM method"), methods, s.comMethod);
    anthropometry_ = choice("anthropometry", tr("Body model"),
                            {{tr("Brenière (COM height from body height)"), "breniere"},
                             {tr("segment table (Winter 2009)"), "winter"}},
                            s.anthropometry);
    forceOffset_ = choice(
        "forceOffset", tr("Horizontal force offset"),
        {{tr("removed (its mean over the trial)"), "mean"}, {tr("kept as recorded"), "none"}}, s.forceOffset);
    forceOffset_->setToolTip(
        tr("For the COM from the forces (zero point, instantaneous): a plate that is not zeroed reads a "
           "constant horizontal force, which integrated twice drifts without bound."));
    units_ = choice("units", tr("Display units"),
                    {{tr("centimetres (cm, cm², cm/s)"), "cm"}, {tr("millimetres (mm, mm², mm/s)"), "mm"}},
                    s.cm ? "cm" : "mm");
    auto* an = new QWidget(this);
    auto* af = new QFormLayout(an);
    af->addRow(tr("Preset:"), preset_);
    af->addRow(tr("Ellipse:"), ellipse_);
    af->addRow(tr("COM method:"), com_);
    af->addRow(tr("Body model:"), anthropometry_);
    af->addRow(tr("Horizontal force offset:"), forceOffset_);
    af->addRow(tr("Display units:"), units_);
    auto* warn = new QLabel(
        tr("Norms are compared only with results analysed with the norms' conventions (preset bds)."), this);
    warn->setWordWrap(true);
    af->addRow(warn);

    clinic_ = new QPlainTextEdit(s.clinic, this);
    clinic_->setObjectName("clinic");
    clinic_->setAccessibleName(tr("Clinic header"));
    clinic_->setMaximumHeight(80);
    examiner_ = new QLineEdit(s.examiner, this);
    examiner_->setObjectName("examiner");
    examiner_->setAccessibleName(tr("Examiner"));
    language_ = new QComboBox(this);
    language_->setObjectName("language");
    language_->setAccessibleName(tr("Language"));
    language_->addItem(QStringLiteral("English"), "en");
    language_->addItem(QStringLiteral("Italiano"), "it");
    language_->setCurrentIndex(std::max(0, language_->findData(s.language)));
    speak_ = new QCheckBox(tr("Speak the instructions (espeak-ng)"), this);
    speak_->setChecked(s.speak);
    auto* rep = new QWidget(this);
    auto* rf = new QFormLayout(rep);
    rf->addRow(tr("Clinic header:"), clinic_);
    rf->addRow(tr("Examiner:"), examiner_);
    rf->addRow(tr("Language (next start):"), language_);
    rf->addRow(speak_);

    auto* tabs = new QTabWidget(this);
    tabs->addTab(dev, tr("Devices"));
    tabs->addTab(an, tr("Analysis"));
    tabs->addTab(rep, tr("Report and language"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(tabs);
    lay->addWidget(buttons);
}

AppSettings SettingsDialog::settings() const {
    AppSettings s = initial_;
    s.plate.length_ap = len_->value() / 1000.0;
    s.plate.width_ml = wid_->value() / 1000.0;
    s.plate.surface_from_origin_ap = oap_->value() / 1000.0;
    s.plate.surface_from_origin_ml = oml_->value() / 1000.0;
    s.plate.surface_from_origin_down = odown_->value() / 1000.0;
    s.flip_ap = flipAp_->isChecked();
    s.flip_ml = flipMl_->isChecked();
    s.serialPort = port_->text().trimmed();
    auto metres = [](const QDoubleSpinBox* b, double minMm) -> std::optional<double> {
        return b->value() >= minMm ? std::optional<double>(b->value() / 1000.0) : std::nullopt;
    };
    s.serialDevice.cells_ap_m = metres(cellsAp_, 1);
    s.serialDevice.cells_ml_m = metres(cellsMl_, 1);
    if (!s.serialDevice.cells_ap_m || !s.serialDevice.cells_ml_m)  // both, or neither
        s.serialDevice.cells_ap_m = s.serialDevice.cells_ml_m = std::nullopt;
    s.serialDevice.imu_height_m = metres(imuHeight_, 101);  // the analysis needs more than 0.1 m
    s.preset = preset_->currentData().toString();
    s.ellipse = ellipse_->currentData().toString();
    s.comMethod = com_->currentData().toString();
    s.anthropometry = anthropometry_->currentData().toString();
    s.forceOffset = forceOffset_->currentData().toString();
    s.cm = units_->currentData().toString() == "cm";
    s.clinic = clinic_->toPlainText();
    s.examiner = examiner_->text().trimmed();
    s.language = language_->currentData().toString();
    s.speak = speak_->isChecked();
    return s;
}

}  // namespace swaylab
