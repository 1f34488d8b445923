#pragma once
// Every kind of device, declared once: how it is spelt (`sim`, `serial:PATH`, `wbb:PATH`,
// `replay:FILE`, as `swaylab-cli record --device` takes it and as every trial file records it), its
// label, what its argument is, how to find candidates on this machine, and how to make it. The GUI's
// device chooser and the CLI both read this list. Adding a device is one entry here.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "swaylab/devices/device.h"

namespace swaylab {

/// What a device needs to know about the trial it records: the simulator takes the subject and the
/// condition's model from here; real hardware ignores it.
struct DeviceContext {
    double height_m = 1.70;
    double mass_kg = 70.0;
    std::string condition = "eo-firm";  // a simulator model: eo-firm, ec-firm, eo-foam, ec-foam
    double duration_s = 600.0;          // the longest the device may run [s]
    double step_on_at_s = 0.0;          // the simulated subject steps on after this time [s]
    std::uint64_t seed = 1;
    double speed = 1.0;  // the simulator's pace: times faster than real time
};

struct DeviceKind {
    std::string id;             // the spelling before ':' ("sim", "serial", "wbb", "replay")
    const char* label;          // English, translated by the GUI (context "Devices")
    const char* argument;       // what follows ':' ("PATH", "FILE"), or nullptr for none
    const char* argumentLabel;  // e.g. "serial port" (translated by the GUI)
    /// Candidates for the argument on this machine (ports, boards); empty when none or unknown.
    std::function<std::vector<std::string>()> discover;
    /// Makes the device; throws std::invalid_argument (or the reader's ReadError) when it cannot.
    std::function<std::unique_ptr<Device>(const std::string& argument, const DeviceContext&)> make;
};

/// Every kind, in the order the GUI offers them.
const std::vector<DeviceKind>& deviceKinds();
/// The kind of a spec ("serial:/dev/ttyUSB0" → serial); nullptr for an unknown one.
const DeviceKind* deviceKindOf(const std::string& spec);
/// "sim|serial:PATH|wbb:PATH|replay:FILE", for help texts and messages.
std::string deviceSpecForms();
/// Makes the device a spec names; std::invalid_argument naming the expected forms for a bad spec.
std::unique_ptr<Device> makeDevice(const std::string& spec, const DeviceContext& ctx);

}  // namespace swaylab
