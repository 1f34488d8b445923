#pragma once
// Other tools' names for SwayLab's measures, declared once: `analyze --feature-names SCHEME` gives
// each measure also under the tool's own name, in the tool's own units, so that old and new results
// can be pooled or diffed directly.
//
// quijoux2021: the 72 features of the Python toolbox of Quijoux et al. (2021, Physiol Rep 9:e15067;
// github.com/Jythen/code_descriptors_postural_control), in its units (cm, cm², cm/s, Hz, s, deg).
// Their values are the toolbox's only under its conventions (Conventions::preset_quijoux2021), which
// featureNameConflicts() checks.
#include <optional>
#include <string>
#include <vector>

#include "swaylab/core/conventions.h"
#include "swaylab/core/measures.h"

namespace swaylab {

struct FeatureName {
    const char* name;     // the tool's name, e.g. "rms_AP"
    const char* measure;  // SwayLab's measure id, e.g. "cop.rms.ap"
};

/// The schemes `--feature-names` knows.
std::vector<std::string> featureNameSchemes();
/// One scheme's names in the tool's order; throws AnalysisError naming the schemes for another.
const std::vector<FeatureName>& featureNames(const std::string& scheme);
/// The preset whose conventions give a scheme's values ("quijoux2021" → preset quijoux2021).
Conventions featureNamePreset(const std::string& scheme);
/// The options (describe() names) on which `c` differs from the scheme's preset, but for those a
/// pipeline may change (resample, lowpass, trim, and the COM's and the plate's options): empty when
/// the named values are the tool's.
std::vector<std::string> featureNameConflicts(const std::string& scheme, const Conventions& c);

/// A SwayLab value in the centimetre–degree units such tools use: m → cm, m² → cm², m/s → cm/s,
/// m²/s → cm²/s, m²/Hz → cm²/Hz, 1/m → 1/cm, rad → deg; others unchanged. Returns (value, unit).
std::pair<double, std::string> toCentimetreUnits(double si, const std::string& unit);

struct NamedFeature {
    std::string name, measure, unit;  // unit: the tool's
    std::optional<double> value;      // nullopt when the measure is null (reason: the measure's)
    Text reason;
};
/// Every name of the scheme with its measure's value from `m`, in the tool's units.
std::vector<NamedFeature> namedFeatures(const std::string& scheme, const MeasureSet& m);

}  // namespace swaylab
