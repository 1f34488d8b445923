#pragma once
// Exports of a study for other tools and for research: one CSV per trial (raw channels, COP, every
// COM estimate, IMU angle, SI units), the JSON results of every trial, a one-row-per-trial summary
// CSV, and — anonymised — pseudonymous patient ids, the age in years, days since the patient's first
// visit instead of dates, and no names, MRNs or birth dates. Every file is written atomically (0600);
// file names are trial UUIDs, never names or paths found inside imported files.
#include <QString>
#include <functional>
#include <string>
#include <vector>

#include "swaylab/core/analysis.h"
#include "swaylab/storage/study.h"

namespace swaylab {

/// The per-trial CSV: time, raw plate channels (or the file's own lab-frame channels), COP, each COM
/// estimate, IMU angle and IMU COM; empty cells where a value does not exist.
std::string trialCsv(const Recording& rec, const TrialResult& r);

struct ExportOptions {
    bool anonymise = false;
    bool csv = true;  // the per-trial CSV files (large); results and summary are always written
    /// Anonymised: a condition that is not a code (free text a user typed, which may name the
    /// patient) is exported as "other" unless this is set.
    bool freeTextConditions = false;
};

struct ExportSummary {
    std::size_t trials = 0;
    std::size_t deletedPatientTrials = 0;  // trials of soft-deleted patients, left out
    std::vector<std::string> errors;       // trials that could not be read, with the file and the cause
};

/// Writes `<out>/results.json`, `<out>/summary.csv` and `<out>/trials/<uuid>.csv`. Re-analyses each
/// trial with the conventions recorded with its results. `progress(done, total)` may return false to
/// cancel. Throws StorageError when the output folder cannot be created or written.
ExportSummary exportStudy(const Study& study, const QString& out, const ExportOptions& opt,
                          const std::function<bool(std::size_t, std::size_t)>& progress = {});

/// A stable pseudonym for a patient of this study ("P-" + 10 hex digits): HMAC-free keyed hash of the
/// study's secret salt (created once, 0600, `<study>/.pseudonym-salt`) and the patient id.
QString patientPseudonym(const Study& study, qint64 patientId);

}  // namespace swaylab
