#pragma once
// Normative comparison: published tables (resources/norms/*.json, each with its citation) of
// mean ± SD by age group and condition, the z-score and a percentile band of a patient's value,
// and the refusal when the trial's conventions differ from those the norms were computed with.
#include <QString>
#include <optional>
#include <vector>

#include "swaylab/core/conventions.h"

namespace swaylab {

struct NormEntry {
    QString group, condition, measure;  // measure: SwayLab measure id (SI)
    double mean = 0, sd = 0;            // in the table's unit
    double to_si = 1;                   // table unit → SI factor
    QString unit;                       // the table's unit (cm^2, cm/s, Hz)
    /// The subjects' percentiles where the table has them: (percent, value in the table's unit),
    /// ascending (BDS: P5, P25, P50, P75, P95).
    std::vector<std::pair<double, double>> percentiles;
};

struct NormTable {
    QString id, name, citation, statistic, groupNote, preset;
    struct Group {
        QString id, label;
        double age_min = 0, age_max = 200;  // [years), lower bound inclusive
    };
    std::vector<Group> groups;
    std::vector<NormEntry> entries;
    QString groupFor(double ageYears) const;
    const NormEntry* find(const QString& group, const QString& condition, const QString& measure) const;
    /// Whether the table has norms for this measure id (in any group or condition).
    bool hasNorms(const QString& measure) const;
};

/// Loads one table; throws std::runtime_error naming the file and the field.
NormTable loadNormTable(const QString& path);
/// The tables shipped in the resources (BDS 2016, PDS 2017).
std::vector<NormTable> builtinNormTables();

enum class NormBand { Typical, Borderline, Outside, BelowTypical };

/// How a percentile was found: from the subjects' own percentiles, or — where a table has only
/// mean ± SD — from a log-normal distribution with that mean and SD (sway measures are positive and
/// right-skewed: the BDS area's SD is close to its mean, which a normal distribution would put
/// below zero for many subjects).
enum class PercentileMethod { SubjectPercentiles, LogNormal };

struct NormComparison {
    bool refused = false;
    QString reason;           // why refused, in words (the differing conventions), or why there is no norm
    std::optional<double> z;  // (x − mean)/SD, as published tables report it
    std::optional<double> percentile;  // [0, 100]; with subject percentiles, clamped to their range
    bool beyondTable = false;          // below the lowest or above the highest tabulated percentile
    PercentileMethod method = PercentileMethod::LogNormal;
    NormBand band = NormBand::Typical;
    std::optional<NormEntry> norm;  // a copy: the comparison outlives the table
    QString group;                  // the table's group id ("young", "old")
};

/// A norm group for display, in the user's language: the built-in tables' ids ("young", "old"),
/// translated; another table's own ids as they are.
QString normGroupName(const QString& id);

/// Compares `valueSi` of `measure` for a patient of `ageYears` in `condition` with the table.
/// `conventions` are those recorded with the trial's results ((name, value) pairs). Sway measures
/// are worse when larger; the band comes from the percentile: up to the 75th typical, 75th–95th
/// borderline, above the 95th outside, below the 5th below typical.
NormComparison compareWithNorms(const NormTable& t, const QString& measure, double valueSi, double ageYears,
                                const QString& condition,
                                const std::vector<std::pair<std::string, std::string>>& conventions);

/// The option differences between recorded conventions and a preset ("ellipse: confidence ≠ prediction").
QStringList conventionDifferences(const std::vector<std::pair<std::string, std::string>>& recorded,
                                  const std::string& preset);

/// "within norms" (to the 75th percentile), "borderline" (75th–95th), "above norms" (beyond the
/// 95th), "below norms" (under the 5th).
QString bandText(NormBand b);
/// "P62", "> P95"; with the method: "P40 (log-normal from mean ± SD)".
QString percentileText(const NormComparison& c, bool withMethod = false);
QString percentileMethodText(PercentileMethod m);
/// Standard normal cumulative distribution.
double normalCdf(double z);

}  // namespace swaylab
