// Fixtures shared by the UI tests: a patient created and selected through the patients panel, and
// guided-session options that run a protocol unattended and fast (no countdown, automatic tare and
// start, a fixed simulator seed).
#pragma once

#include "fixtures.h"
#include "swaylab/ui/guided_session.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patients_panel.h"

namespace swaylab::test {

inline qint64 addPatient(MainWindow& w, const QString& name, const QString& mrn, double height_cm,
                         double mass_kg, const QString& birth_date = QStringLiteral("1950-05-05")) {
    Patient p = patient(name, height_cm, mass_kg, mrn);
    p.birth_date = birth_date;
    const qint64 id = w.patients()->createPatient(p);
    w.patients()->selectPatient(id);
    return id;
}

inline GuidedOptions fastOptions() {
    GuidedOptions o;
    o.auto_tare = true;
    o.auto_start = true;
    o.auto_continue = true;
    o.fast = true;
    o.countdown_s = 0;
    o.seed = 5;
    o.examiner = "test";
    return o;
}

}  // namespace swaylab::test
