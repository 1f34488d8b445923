#include "swaylab/ui/device_chooser.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileDialog>
#include <QInputDialog>
#include <QSettings>
#include <algorithm>

#include "swaylab/devices/device_registry.h"

namespace swaylab {

DeviceChooser::DeviceChooser(QWidget* parent) : QComboBox(parent) {
    setObjectName("deviceChooser");
    setAccessibleName(tr("Device"));
    for (const DeviceKind& k : deviceKinds())
        addItem(
            QCoreApplication::translate("Devices", k.label) + (k.argument ? QStringLiteral("…") : QString()),
            QString::fromStdString(k.id));
}

std::string DeviceChooser::kindId() const {
    return currentData().toString().toStdString();
}

std::optional<std::string> DeviceChooser::askSpec() {
    const std::string id = kindId();
    const DeviceKind* kind = deviceKindOf(id);
    if (!kind) return std::nullopt;
    if (!kind->argument) return id;
    const QString title = QCoreApplication::translate("Devices", kind->label);
    const QString what = QCoreApplication::translate("Devices", kind->argumentLabel);
    QSettings settings;
    const QString key = QStringLiteral("devices/last_%1").arg(QString::fromStdString(id));
    QString arg;
    bool ok = false;
    if (id == "replay") {
        arg = QFileDialog::getOpenFileName(
            this, title, settings.value(key).toString(),
            tr("Recordings (*.h5 *.c3d *.C3D *.csv *.tsv *.txt);;All files (*)"));
        ok = !arg.isEmpty();
    } else {
        QStringList found;
        if (kind->discover)
            for (const auto& c : kind->discover()) found << QString::fromStdString(c);
        const QString last = settings.value(key).toString();
        if (!found.isEmpty()) {
            arg = QInputDialog::getItem(this, title, tr("%1:").arg(what), found,
                                        std::max<qsizetype>(0, found.indexOf(last)), true, &ok);
        } else {
            arg = QInputDialog::getText(this, title, tr("None found on this computer. %1:").arg(what),
                                        QLineEdit::Normal, last, &ok);
        }
    }
    if (!ok || arg.isEmpty()) return std::nullopt;
    settings.setValue(key, arg);
    return id + ":" + arg.toStdString();
}

GuidedSession::DeviceFactory deviceFactoryFor(const std::string& spec, const Patient& patient,
                                              double simSpeed) {
    DeviceContext base;
    if (patient.height_cm > 0) base.height_m = patient.height_cm / 100.0;
    if (patient.mass_kg > 0) base.mass_kg = patient.mass_kg;
    base.step_on_at_s = 1.0;  // an empty plate first: the tare
    base.speed = simSpeed;
    return [spec, base](const ProtocolStep& s, const Protocol& p) -> std::unique_ptr<Device> {
        DeviceContext c = base;
        c.condition = s.condition.simModel.toStdString();
        c.duration_s = std::min(7200.0, p.trialSeconds() + 600.0);  // the examiner may take a while
        c.seed = static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
        return makeDevice(spec, c);
    };
}

}  // namespace swaylab
