#include "swaylab/devices/device_registry.h"

#include <QSerialPortInfo>
#include <QtGlobal>

#include "swaylab/devices/reader.h"
#include "swaylab/devices/replay_device.h"
#include "swaylab/devices/serial_device.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/devices/wbb_device.h"

namespace swaylab {

const std::vector<DeviceKind>& deviceKinds() {
    static const std::vector<DeviceKind> kinds = {
        {"sim",
         QT_TRANSLATE_NOOP("Devices", "Simulator"),
         nullptr,
         nullptr,
         {},
         [](const std::string&, const DeviceContext& c) -> std::unique_ptr<Device> {
             SimulationParams p;
             p.height_m = c.height_m;
             p.mass_kg = c.mass_kg;
             if (c.condition == "eo-firm" || c.condition == "ec-firm" || c.condition == "eo-foam" ||
                 c.condition == "ec-foam")
                 p.condition = c.condition;
             p.duration_s = c.duration_s;
             p.step_on_at_s = c.step_on_at_s;
             p.seed = c.seed;
             return std::make_unique<SimulatorDevice>(p, SimulatorDevice::Pacing::RealTime, 0.02,
                                                      c.speed > 0 ? c.speed : 1.0);
         }},
        {"serial", QT_TRANSLATE_NOOP("Devices", "Serial device (SwayLab line protocol)"), "PATH",
         QT_TRANSLATE_NOOP("Devices", "serial port"),
         [] {
             std::vector<std::string> ports;
             for (const QSerialPortInfo& p : QSerialPortInfo::availablePorts())
                 ports.push_back(p.systemLocation().toStdString());
             return ports;
         },
         [](const std::string& path, const DeviceContext&) -> std::unique_ptr<Device> {
             return std::make_unique<SerialDevice>(QString::fromStdString(path));
         }},
        {"wbb", QT_TRANSLATE_NOOP("Devices", "Wii Balance Board"), "PATH",
         QT_TRANSLATE_NOOP("Devices", "event device"),
         [] {
             std::vector<std::string> boards;
             for (const auto& b : discoverBalanceBoards()) boards.push_back(b.path);
             return boards;
         },
         [](const std::string& path, const DeviceContext&) -> std::unique_ptr<Device> {
             return std::make_unique<WbbDevice>(QString::fromStdString(path));
         }},
        {"replay",
         QT_TRANSLATE_NOOP("Devices", "Replay a recording"),
         "FILE",
         QT_TRANSLATE_NOOP("Devices", "recording file"),
         {},
         [](const std::string& file, const DeviceContext&) -> std::unique_ptr<Device> {
             return std::make_unique<ReplayDevice>(readRecording(file), ReplayDevice::Pacing::RealTime, 1.0,
                                                   "replay:" + file);
         }},
    };
    return kinds;
}

const DeviceKind* deviceKindOf(const std::string& spec) {
    const std::string id = spec.substr(0, spec.find(':'));
    for (const auto& k : deviceKinds())
        if (k.id == id) return &k;
    return nullptr;
}

std::string deviceSpecForms() {
    std::string forms;
    for (const auto& k : deviceKinds())
        forms += (forms.empty() ? "" : "|") + k.id + (k.argument ? std::string(":") + k.argument : "");
    return forms;
}

std::unique_ptr<Device> makeDevice(const std::string& spec, const DeviceContext& ctx) {
    const DeviceKind* kind = deviceKindOf(spec);
    const auto colon = spec.find(':');
    const std::string arg = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
    if (!kind || (kind->argument && arg.empty()) || (!kind->argument && colon != std::string::npos))
        throw std::invalid_argument("device '" + spec + "': expected " + deviceSpecForms());
    return kind->make(arg, ctx);
}

}  // namespace swaylab
