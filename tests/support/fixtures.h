// Fixtures shared by the test and benchmark executables: a patient record and a simulated recording
// as a real device delivers it. Header-only; each executable includes what it uses.
#pragma once

#include <QString>
#include <vector>

#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/study.h"

namespace swaylab::test {

/// A patient with the fields the registry requires (height [cm] and mass [kg]) and an optional MRN.
inline Patient patient(const QString& name, double height_cm = 170, double mass_kg = 70,
                       const QString& mrn = {}) {
    Patient p;
    p.name = name;
    p.mrn = mrn;
    p.height_cm = height_cm;
    p.mass_kg = mass_kg;
    return p;
}

/// The simulator's recording without its ground-truth channels: the raw plate and IMU channels a
/// real device delivers (and the trial file stores) and nothing else.
inline Recording deviceRecording(const SimulationParams& sp) {
    Recording rec = simulate(sp);
    for (auto* truth : {&rec.truth_com_ap, &rec.truth_com_ml, &rec.truth_cop_ap, &rec.truth_cop_ml,
                        &rec.truth_theta_ap, &rec.truth_theta_ml})
        truth->clear();
    return rec;
}

/// Stores `count` simulated eo-firm trials of `base` (seeds seed0, seed0 + 1, …) for the patient,
/// analysed with the default conventions; returns their UUIDs.
inline std::vector<QString> storeSimulatedTrials(Study& s, qint64 patientId, int count, SimulationParams base,
                                                 std::uint64_t seed0) {
    std::vector<QString> uuids;
    for (int i = 0; i < count; ++i) {
        base.seed = seed0 + static_cast<std::uint64_t>(i);
        const Recording rec = simulate(base);
        const TrialResult r = analyze(rec, AnalysisOptions{});
        TrialInfo info;
        info.patient_id = std::to_string(patientId);
        info.condition = "eo-firm";
        uuids.push_back(s.storeTrial(rec, info, &r));
    }
    return uuids;
}

}  // namespace swaylab::test
