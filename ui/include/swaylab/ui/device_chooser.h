#pragma once
// The toolbar's device chooser, filled from the device registry (devices/device_registry.h), and the
// devices of a guided run made from the chosen spec.
#include <QComboBox>
#include <optional>
#include <string>

#include "swaylab/storage/study.h"
#include "swaylab/ui/guided_session.h"

namespace swaylab {

class DeviceChooser : public QComboBox {
    Q_OBJECT
  public:
    explicit DeviceChooser(QWidget* parent = nullptr);
    /// The chosen kind ("sim", "serial", ...).
    std::string kindId() const;
    /// The full spec of the chosen device ("serial:/dev/ttyUSB0"): asks for its argument where it
    /// has one (the candidates found on this machine, else a path; a file dialog for a replay).
    /// nullopt when the user cancels.
    std::optional<std::string> askSpec();
};

/// The devices of a guided run: one per trial, from `spec`; the simulator takes the patient's
/// height and mass and each step's condition model, and starts with an empty plate (for the tare);
/// it runs `simSpeed` times faster than real time (demonstrations; 1: real time).
GuidedSession::DeviceFactory deviceFactoryFor(const std::string& spec, const Patient& patient,
                                              double simSpeed = 1.0);

}  // namespace swaylab
