#pragma once
// Every convention choice on which public tools disagree is a named option here, recorded with
// each result (science.md §7). The default preset `bds` equals the conventions of the BDS/PDS
// normative data (Santos & Duarte 2016; dos Santos et al. 2017), so z-scores against them are valid.
#include <string>
#include <utility>
#include <vector>

namespace swaylab {

enum class EllipseKind {
    Prediction,  // π·k·√(λ1λ2), k = F.95(2,n−2)·2(n−1)(n+1)/(n(n−2)) (Schubert & Kirchner 2014)
    Confidence,  // 2π·F.95[2,n−2]·√(s_ap² s_ml² − s_apml²)  (Prieto et al. 1996)
    Chi2         // π·5.991·√(λ1λ2)
};
enum class Detrend { None, Constant, Linear };
enum class SpectralIntegration { Sum, Trapezoid };
enum class ComMethod { IpFilter, ZeroPoint, Instantaneous, Lowpass, Imu };
enum class Anthropometry { Breniere, Winter };
/// What is done with the horizontal forces' offset before the force-based COM estimates
/// (zero_point, instantaneous): in quiet stance the COM has no mean horizontal acceleration, so a
/// mean horizontal force is an offset (a plate not zeroed, or not level), and integrated twice it
/// grows as t²: the 12 BDS trials have 0.1–8.6 N, which made the zero-point COM drift by metres.
enum class ForceOffset { Mean, None };

struct Conventions {
    std::string preset = "bds";
    EllipseKind ellipse = EllipseKind::Prediction;
    int velocity_divisor_ddof = 0;  // mean velocity = path / ((N − ddof)/fs): 0 → N (BDS), 1 → N−1
    int moments_ddof = 1;           // divisor N − ddof for variances, covariances and RMS of the
                                    // mean-removed signal
    double welch_segment_s = 0.0;   // Welch segment length [s]; 0 → half the signal (BDS)
    double welch_overlap = 0.5;     // overlap as a fraction of the segment (BDS: N/4 of N/2 = 0.5)
    int welch_nfft = 0;             // FFT length [samples]: 0 → segment, −1 → signal length
    Detrend detrend = Detrend::Constant;  // per Welch segment
    double band_min_hz = 0.0;             // spectral measures integrate over [band_min, band_max]
    double band_max_hz = 0.0;             // 0 → Nyquist
    SpectralIntegration integration = SpectralIntegration::Trapezoid;
    double lowpass_hz = 0.0;   // 0 → no pre-filter; else zero-phase Butterworth (cut-off
                               // corrected for the forward–backward pass)
    double resample_hz = 0.0;  // 0 → keep the recorded rate
    double trim_s = 0.0;       // seconds removed at both the start and the end
    ComMethod com_method = ComMethod::IpFilter;
    Anthropometry anthropometry = Anthropometry::Breniere;
    ForceOffset force_offset = ForceOffset::Mean;  // removed from F_ap, F_ml over the analysed part
    double fz_threshold_fraction = 0.05;           // mask COP where Fz < fraction · body weight
    double fz_threshold_n = 20.0;                  // ... or below this when body mass is unknown [N]

    static Conventions preset_bds();
    static Conventions preset_prieto1996();
    /// Throws AnalysisError naming the preset when unknown.
    static Conventions fromPreset(const std::string& name);
    static std::vector<std::string> presetNames();

    /// Sets one option by its command-line name (without "--"), e.g. ("ellipse", "confidence").
    /// Throws AnalysisError with the expected values when the name or value is not valid.
    void set(const std::string& option, const std::string& value);
    static std::vector<std::string> optionNames();
    /// The inverse of describe(): conventions from the (name, value) pairs recorded with a result.
    /// Unknown names (a newer version's options) are ignored; malformed values throw AnalysisError.
    static Conventions fromDescription(const std::vector<std::pair<std::string, std::string>>& d);

    /// Every option as (name, value) in a stable order, for JSON, HDF5 attributes and reports.
    std::vector<std::pair<std::string, std::string>> describe() const;
    /// Whether two results are comparable (same options that change the normative measures).
    bool sameMeasureConventions(const Conventions& other) const;
};

const char* toString(EllipseKind);
const char* toString(Detrend);
const char* toString(SpectralIntegration);
const char* toString(ComMethod);
const char* toString(Anthropometry);
const char* toString(ForceOffset);
ComMethod comMethodFromString(const std::string&);

}  // namespace swaylab
