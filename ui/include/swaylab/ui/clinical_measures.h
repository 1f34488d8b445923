#pragma once
// What a clinician reads first: the measures that have norms, each at sensible precision with the
// norm's median and P5–P95 range in the same unit, the band and a plain-language note; and the
// session's quotients (Romberg, the mCTSIB sensory ratios) from the registry's key measures. The
// review, the patient page and the report all read them from here.
#include <QString>
#include <QStringList>
#include <optional>
#include <string>
#include <vector>

#include "swaylab/storage/study.h"
#include "swaylab/ui/norms.h"

namespace swaylab {

/// The median of `v` (the mean of the two middle values for an even count); NaN when empty. The
/// norms are medians of each subject's trials, so a patient's value is the median of the trials too.
double median(std::vector<double> v);

/// `v` with `digits` significant digits in the user's locale ("2.17", "217", "0.851").
QString significant(double v, int digits = 3);

struct ClinicalRow {
    std::string id;  // measure id
    QString name, value, unit;
    /// The norm in the value's unit: "median (P5–P95)" where the table has the subjects'
    /// percentiles, else "mean ± SD"; empty without a norm.
    QString norm;
    QString band;  // "within norms · P62"; "not compared" with the reason in `note`
    std::optional<NormBand> bandKind;
    QString note;  // in plain words: how the value stands against healthy people of that age
};

/// The trunk's sway measures shown for a trunk IMU recorded alone (a phone export), in the review's
/// clinical table and the report, in this order; the norm tables have none of them.
const std::vector<std::string>& trunkMeasureIds();

/// The rows of one trial's measures that have norms in `table` (plus the equilibrium score, which
/// has none but is read clinically), in the order of the measure table. `age` < 0: no comparison.
std::vector<ClinicalRow> clinicalRows(const std::vector<StoredMeasure>& measures, const NormTable& table,
                                      double age, const QString& condition,
                                      const std::vector<std::pair<std::string, std::string>>& conventions,
                                      bool cm);

struct SessionQuotient {
    QString name;         // "Romberg quotient"
    QString ratio;        // what is divided by what: "eyes closed / eyes open, firm"
    std::string measure;  // the measure compared
    double value = 0;
};

/// A visit's quotients and ratios, from the registry rows alone: the trials of `day` (YYYY-MM-DD,
/// as recorded_utc begins) that are complete, not rejected in review, not deleted and have a
/// quiet-stance condition; per condition the median of each key measure over its trials.
struct SessionSummary {
    QString day;
    std::vector<SessionQuotient> quotients;
    std::vector<std::pair<QString, double>> equilibriumScores;  // condition label, score
    /// One line each: "Romberg quotient (…), COP ellipse area: 1.23"; "Equilibrium score, …: 91.2".
    QStringList lines() const;
};
SessionSummary sessionSummary(const std::vector<TrialRow>& trials, const QString& day);
/// The latest day of `trials` (YYYY-MM-DD), empty without trials.
QString latestDay(const std::vector<TrialRow>& trials);
/// Whether a trial is of the limits of stability (its results are per direction, not sway).
bool isLosTrial(const QString& protocol, const QString& condition);

}  // namespace swaylab
