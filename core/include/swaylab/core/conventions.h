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
/// How the PSD is summed into powers: Σp·Δf (Sum), the trapezoid rule, or Σp without the bin width
/// (Bins: the Quijoux et al. 2021 toolbox's total power and energy bands, unit m²/Hz).
enum class SpectralIntegration { Sum, Trapezoid, Bins };
/// F50/F95: interpolated between the bins where the cumulative power crosses the fraction
/// (SwayLab), or the first bin whose cumulative power reaches it (Quijoux et al. 2021).
enum class PowerQuantile { Interpolated, Bin };
/// Fractal dimension (curve length): Diameter — log n / log(n·d/L) with n = N − 1 steps and d the
/// largest distance between two points (Prieto 1996); Ellipse — log N / log(N·d/L) with N samples and
/// d = √(4·A95/π) of the 95 % ellipse (Quijoux et al. 2021's code).
enum class FractalDimension { Diameter, Ellipse };
/// Where the position measures take their origin from: the mean of the analysed signal (Analysed),
/// or the mean of the analysed stretch as recorded, before resampling and low-pass (Recording: the
/// toolbox of Quijoux et al. 2021 centres its input once and never again).
enum class Centre { Analysed, Recording };
/// --resample: linear interpolation after an anti-alias low-pass, or SWARII (Audiffren & Contal
/// 2016, Sensors 16:1208) as the Quijoux et al. 2021 toolbox applies it (dsp.h: swarii).
enum class ResampleMethod { Linear, Swarii };
/// --lowpass: Effective — a 2nd-order Butterworth per pass with the cut-off corrected so that the
/// forward–backward pair is −3 dB at fc (Winter 2009), long odd padding; Scipy — scipy.signal.butter
/// (4, fc) run by scipy.signal.filtfilt with its defaults (−6 dB at fc; Quijoux et al. 2021).
enum class LowpassDesign { Effective, Scipy };
/// Stabilogram diffusion (diffusion.h). Regions: Fixed — short-term lags up to 0.5 s, long-term
/// 2–10 s (Collins & De Luca 1993); LeastRmse — lags up to N/3, the boundary between 0.3 s and 2.5 s
/// where each log–log fit has the least RMS residual (Quijoux et al. 2021's code).
enum class SdaRegions { Fixed, LeastRmse };
/// Diffusion coefficients: Slope — half the slope of MSD against Δt [m²/s] (Collins & De Luca
/// 1993); LogIntercept — the MSD at Δt = 1 s read off each log–log line [m²] (Quijoux et al. 2021).
enum class SdaDiffusion { Slope, LogIntercept };
/// The critical point: where the two linear fits cross, or where the two log–log lines cross (its
/// time capped at the largest lag; Quijoux et al. 2021).
enum class SdaCritical { Linear, LogLog };
/// Measures of too short a trial: null below SwayLab's minimum durations (SwayLab: 2 s for the
/// time domain, 10 s for spectra, 20 s for the diffusion), or computed whenever the computation can
/// be made (None, as the Quijoux et al. 2021 toolbox does: a 10-s trial after SWARII lasts 9.92 s).
enum class DurationLimits { SwayLab, None };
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
    ResampleMethod resample_method = ResampleMethod::Linear;
    LowpassDesign lowpass_design = LowpassDesign::Effective;
    Centre centre = Centre::Analysed;
    PowerQuantile power_quantile = PowerQuantile::Interpolated;
    FractalDimension fractal_dimension = FractalDimension::Diameter;
    int mean_frequency_ddof = -1;  // mean frequency's velocity: path / ((N − ddof)/fs); −1 → the
                                   // mean velocity's (velocity_divisor_ddof)
    int area_rate_ddof = 0;        // sway area per second: Σ triangles / (2·(N − ddof)/fs)
    SdaRegions sda_regions = SdaRegions::Fixed;
    SdaDiffusion sda_diffusion = SdaDiffusion::Slope;
    SdaCritical sda_critical = SdaCritical::Linear;
    double sway_density_radius_m = 0.003;  // sway density: the radius of the circle [m]
    DurationLimits duration_limits = DurationLimits::SwayLab;
    /// A family's minimum duration [s] under duration_limits: `swaylab` itself, or 0.
    double minimumSeconds(double swaylab) const {
        return duration_limits == DurationLimits::None ? 0.0 : swaylab;
    }
    ComMethod com_method = ComMethod::IpFilter;
    Anthropometry anthropometry = Anthropometry::Breniere;
    ForceOffset force_offset = ForceOffset::Mean;  // removed from F_ap, F_ml over the analysed part
    double fz_threshold_fraction = 0.05;           // mask COP where Fz < fraction · body weight
    double fz_threshold_n = 20.0;                  // ... or below this when body mass is unknown [N]

    static Conventions preset_bds();
    static Conventions preset_prieto1996();
    /// The conventions of the Python toolbox of Quijoux et al. (2021, Physiol Rep 9:e15067), raw
    /// pipeline; with --resample 25 --lowpass 10 its paper's pipeline (SWARII, scipy's Butterworth).
    static Conventions preset_quijoux2021();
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
    /// The options (describe() names) on which this differs from `other`, but for those named in
    /// `except` (also describe() names).
    std::vector<std::string> differences(const Conventions& other,
                                         const std::vector<std::string>& except) const;
};

const char* toString(EllipseKind);
const char* toString(Detrend);
const char* toString(SpectralIntegration);
const char* toString(ComMethod);
const char* toString(Anthropometry);
const char* toString(ForceOffset);
const char* toString(PowerQuantile);
const char* toString(FractalDimension);
const char* toString(Centre);
const char* toString(ResampleMethod);
const char* toString(LowpassDesign);
const char* toString(SdaRegions);
const char* toString(SdaDiffusion);
const char* toString(SdaCritical);
const char* toString(DurationLimits);
ComMethod comMethodFromString(const std::string&);

}  // namespace swaylab
