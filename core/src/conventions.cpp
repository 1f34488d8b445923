#include "swaylab/core/conventions.h"
#include <algorithm>

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <sstream>

#include "swaylab/core/errors.h"

namespace swaylab {
namespace {

double parseNumber(const std::string& option, const std::string& value) {
    double v = 0.0;
    const char* b = value.data();
    const char* e = b + value.size();
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e || !std::isfinite(v))
        throw AnalysisError("--" + option + ": expected a number, got '" + value + "'");
    return v;
}

// One enum option: its value among (text, enumerator) pairs, or an error listing them.
template <class E>
void choose(E& target, const std::string& option, const std::string& value,
            std::initializer_list<std::pair<const char*, E>> values) {
    std::string expected;
    for (const auto& [text, e] : values) {
        if (value == text) {
            target = e;
            return;
        }
        expected += (expected.empty() ? "" : "|") + std::string(text);
    }
    throw AnalysisError("--" + option + ": expected " + expected + ", got '" + value + "'");
}

std::string fmt(double v) {
    std::ostringstream os;
    os.precision(12);
    os << v;
    return os.str();
}

}  // namespace

const char* toString(EllipseKind k) {
    switch (k) {
        case EllipseKind::Prediction:
            return "prediction";
        case EllipseKind::Confidence:
            return "confidence";
        case EllipseKind::Chi2:
            return "chi2";
    }
    return "?";
}
const char* toString(Detrend d) {
    switch (d) {
        case Detrend::None:
            return "none";
        case Detrend::Constant:
            return "constant";
        case Detrend::Linear:
            return "linear";
    }
    return "?";
}
const char* toString(ForceOffset f) {
    return f == ForceOffset::Mean ? "mean" : "none";
}
const char* toString(SpectralIntegration s) {
    return s == SpectralIntegration::Sum ? "sum" : s == SpectralIntegration::Bins ? "bins" : "trapezoid";
}
const char* toString(PowerQuantile q) {
    return q == PowerQuantile::Bin ? "bin" : "interpolated";
}
const char* toString(FractalDimension f) {
    return f == FractalDimension::Ellipse ? "ellipse" : "diameter";
}
const char* toString(Centre c) {
    return c == Centre::Recording ? "recording" : "analysed";
}
const char* toString(ResampleMethod m) {
    return m == ResampleMethod::Swarii ? "swarii" : "linear";
}
const char* toString(LowpassDesign d) {
    return d == LowpassDesign::Scipy ? "scipy" : "effective";
}
const char* toString(SdaRegions r) {
    return r == SdaRegions::LeastRmse ? "least-rmse" : "fixed";
}
const char* toString(SdaDiffusion d) {
    return d == SdaDiffusion::LogIntercept ? "log-intercept" : "slope";
}
const char* toString(DurationLimits d) {
    return d == DurationLimits::None ? "none" : "swaylab";
}
const char* toString(SdaCritical c) {
    return c == SdaCritical::LogLog ? "log-log" : "linear";
}
const char* toString(ComMethod m) {
    switch (m) {
        case ComMethod::IpFilter:
            return "ip_filter";
        case ComMethod::ZeroPoint:
            return "zero_point";
        case ComMethod::Instantaneous:
            return "instantaneous";
        case ComMethod::Lowpass:
            return "lowpass";
        case ComMethod::Imu:
            return "imu";
    }
    return "?";
}
const char* toString(Anthropometry a) {
    return a == Anthropometry::Breniere ? "breniere" : "winter";
}

ComMethod comMethodFromString(const std::string& s) {
    for (auto m : {ComMethod::IpFilter, ComMethod::ZeroPoint, ComMethod::Instantaneous, ComMethod::Lowpass,
                   ComMethod::Imu})
        if (s == toString(m)) return m;
    throw AnalysisError("--com-method: expected ip_filter|zero_point|instantaneous|lowpass|imu, got '" + s +
                        "'");
}

Conventions Conventions::preset_bds() {
    return Conventions{};
}

Conventions Conventions::preset_prieto1996() {
    // Prieto TE, Myklebust JB, Hoffmann RG, Lovett EG, Myklebust BM (1996) Measures of postural
    // steadiness: differences between healthy young and elderly adults. IEEE TBME 43:956–966.
    // COP low-passed at 5 Hz, moments with 1/N, 95 % confidence ellipse, spectrum 0.15–5 Hz.
    Conventions c;
    c.preset = "prieto1996";
    c.ellipse = EllipseKind::Confidence;
    c.velocity_divisor_ddof = 1;
    c.moments_ddof = 0;
    c.welch_segment_s = 0.0;
    c.welch_overlap = 0.5;
    c.detrend = Detrend::Linear;
    c.band_min_hz = 0.15;
    c.band_max_hz = 5.0;
    c.integration = SpectralIntegration::Sum;
    c.lowpass_hz = 5.0;
    return c;
}

Conventions Conventions::preset_quijoux2021() {
    // Quijoux F, Nicolaï A, Chairi I, Bargiotas I, Ricard D, Yelnik A, Oudre L, Bertin-Hugault F,
    // Vidal PP, Vayatis N, Buffat S, Audiffren J (2021) A review of center of pressure (COP)
    // variables to quantify standing balance in elderly people and algorithms for their calculation
    // in Python. Physiol Rep 9:e15067; code github.com/Jythen/code_descriptors_postural_control.
    // Its raw pipeline (the recording's rate, centred once); its paper's pipeline adds --resample 25
    // --lowpass 10 (SWARII, scipy's Butterworth, both set here). docs/conventions.md, feature by
    // feature.
    Conventions c;
    c.preset = "quijoux2021";
    c.ellipse = EllipseKind::Prediction;  // its "confidence ellipse": 2π·F·√det·(n+1)(n−1)/(n(n−2))
    c.velocity_divisor_ddof = 0;
    c.moments_ddof = 0;
    c.welch_segment_s = 10.0;
    c.welch_overlap = 0.5;
    c.welch_nfft = -1;
    c.detrend = Detrend::Linear;
    c.band_min_hz = 0.15;
    c.band_max_hz = 5.0;
    c.integration = SpectralIntegration::Bins;
    c.resample_method = ResampleMethod::Swarii;
    c.lowpass_design = LowpassDesign::Scipy;
    c.centre = Centre::Recording;
    c.power_quantile = PowerQuantile::Bin;
    c.fractal_dimension = FractalDimension::Ellipse;
    c.mean_frequency_ddof = 1;
    c.area_rate_ddof = 1;
    c.sda_regions = SdaRegions::LeastRmse;
    c.sda_diffusion = SdaDiffusion::LogIntercept;
    c.sda_critical = SdaCritical::LogLog;
    c.sway_density_radius_m = 0.003;
    c.duration_limits = DurationLimits::None;
    return c;
}

std::vector<std::string> Conventions::presetNames() {
    return {"bds", "prieto1996", "quijoux2021"};
}

Conventions Conventions::fromPreset(const std::string& name) {
    if (name == "bds") return preset_bds();
    if (name == "prieto1996") return preset_prieto1996();
    if (name == "quijoux2021") return preset_quijoux2021();
    throw AnalysisError("--preset: expected bds|prieto1996|quijoux2021, got '" + name + "'");
}

std::vector<std::string> Conventions::optionNames() {
    return {"preset",
            "ellipse",
            "velocity-divisor",
            "moments-ddof",
            "welch-segment",
            "welch-overlap",
            "welch-nfft",
            "detrend",
            "band",
            "spectral-integration",
            "lowpass",
            "resample",
            "trim",
            "resample-method",
            "lowpass-design",
            "centre",
            "power-quantile",
            "fractal-dimension",
            "mean-frequency-divisor",
            "area-rate-divisor",
            "sda-regions",
            "sda-diffusion",
            "sda-critical",
            "sway-density-radius",
            "duration-limits",
            "com-method",
            "anthropometry",
            "force-offset",
            "fz-threshold"};
}

void Conventions::set(const std::string& option, const std::string& value) {
    auto bad = [&](const std::string& expected) {
        return AnalysisError("--" + option + ": expected " + expected + ", got '" + value + "'");
    };
    if (option == "preset") {
        *this = fromPreset(value);
    } else if (option == "ellipse") {
        if (value == "prediction")
            ellipse = EllipseKind::Prediction;
        else if (value == "confidence")
            ellipse = EllipseKind::Confidence;
        else if (value == "chi2")
            ellipse = EllipseKind::Chi2;
        else
            throw bad("prediction|confidence|chi2");
    } else if (option == "velocity-divisor") {
        if (value == "n")
            velocity_divisor_ddof = 0;
        else if (value == "n-1")
            velocity_divisor_ddof = 1;
        else
            throw bad("n|n-1");
    } else if (option == "moments-ddof") {
        if (value == "0")
            moments_ddof = 0;
        else if (value == "1")
            moments_ddof = 1;
        else
            throw bad("0|1");
    } else if (option == "welch-segment") {
        if (value == "half")
            welch_segment_s = 0.0;
        else {
            double s = parseNumber(option, value);
            if (s <= 0) throw bad("a positive number of seconds or 'half'");
            welch_segment_s = s;
        }
    } else if (option == "welch-overlap") {
        double f = parseNumber(option, value);
        if (f < 0 || f >= 1) throw bad("a fraction in [0, 1)");
        welch_overlap = f;
    } else if (option == "welch-nfft") {
        if (value == "segment")
            welch_nfft = 0;
        else if (value == "signal")
            welch_nfft = -1;
        else {
            double n = parseNumber(option, value);
            if (n < 8 || n != std::floor(n) || n > 1 << 26)
                throw bad("an integer >= 8, 'segment' or 'signal'");
            welch_nfft = static_cast<int>(n);
        }
    } else if (option == "detrend") {
        if (value == "none")
            detrend = Detrend::None;
        else if (value == "constant")
            detrend = Detrend::Constant;
        else if (value == "linear")
            detrend = Detrend::Linear;
        else
            throw bad("none|constant|linear");
    } else if (option == "band") {
        auto colon = value.find(':');
        if (colon == std::string::npos) throw bad("FMIN:FMAX in Hz");
        double lo = parseNumber(option, value.substr(0, colon));
        double hi = parseNumber(option, value.substr(colon + 1));
        if (lo < 0 || (hi != 0 && hi <= lo)) throw bad("FMIN:FMAX with 0 <= FMIN < FMAX (FMAX 0 = Nyquist)");
        band_min_hz = lo;
        band_max_hz = hi;
    } else if (option == "spectral-integration") {
        choose(integration, option, value,
               {{"sum", SpectralIntegration::Sum},
                {"trapezoid", SpectralIntegration::Trapezoid},
                {"bins", SpectralIntegration::Bins}});
    } else if (option == "resample-method") {
        choose(resample_method, option, value,
               {{"linear", ResampleMethod::Linear}, {"swarii", ResampleMethod::Swarii}});
    } else if (option == "lowpass-design") {
        choose(lowpass_design, option, value,
               {{"effective", LowpassDesign::Effective}, {"scipy", LowpassDesign::Scipy}});
    } else if (option == "centre") {
        choose(centre, option, value, {{"analysed", Centre::Analysed}, {"recording", Centre::Recording}});
    } else if (option == "power-quantile") {
        choose(power_quantile, option, value,
               {{"interpolated", PowerQuantile::Interpolated}, {"bin", PowerQuantile::Bin}});
    } else if (option == "fractal-dimension") {
        choose(fractal_dimension, option, value,
               {{"diameter", FractalDimension::Diameter}, {"ellipse", FractalDimension::Ellipse}});
    } else if (option == "mean-frequency-divisor") {
        choose(mean_frequency_ddof, option, value, {{"velocity", -1}, {"n", 0}, {"n-1", 1}});
    } else if (option == "area-rate-divisor") {
        choose(area_rate_ddof, option, value, {{"n", 0}, {"n-1", 1}});
    } else if (option == "sda-regions") {
        choose(sda_regions, option, value,
               {{"fixed", SdaRegions::Fixed}, {"least-rmse", SdaRegions::LeastRmse}});
    } else if (option == "sda-diffusion") {
        choose(sda_diffusion, option, value,
               {{"slope", SdaDiffusion::Slope}, {"log-intercept", SdaDiffusion::LogIntercept}});
    } else if (option == "sda-critical") {
        choose(sda_critical, option, value,
               {{"linear", SdaCritical::Linear}, {"log-log", SdaCritical::LogLog}});
    } else if (option == "duration-limits") {
        choose(duration_limits, option, value,
               {{"swaylab", DurationLimits::SwayLab}, {"none", DurationLimits::None}});
    } else if (option == "sway-density-radius") {
        double r = parseNumber(option, value);
        if (!(r > 0 && r <= 0.1)) throw bad("a radius in metres in (0, 0.1]");
        sway_density_radius_m = r;
    } else if (option == "lowpass") {
        double f = parseNumber(option, value);
        if (f < 0) throw bad("a cut-off in Hz (0 = none)");
        lowpass_hz = f;
    } else if (option == "resample") {
        double f = parseNumber(option, value);
        if (f < 0 || (f > 0 && f < 10)) throw bad("a rate in Hz >= 10 (0 = none)");
        resample_hz = f;
    } else if (option == "trim") {
        double t = parseNumber(option, value);
        if (t < 0) throw bad("seconds >= 0");
        trim_s = t;
    } else if (option == "com-method") {
        com_method = comMethodFromString(value);
    } else if (option == "anthropometry") {
        if (value == "breniere")
            anthropometry = Anthropometry::Breniere;
        else if (value == "winter")
            anthropometry = Anthropometry::Winter;
        else
            throw bad("breniere|winter");
    } else if (option == "force-offset") {
        if (value == "mean")
            force_offset = ForceOffset::Mean;
        else if (value == "none")
            force_offset = ForceOffset::None;
        else
            throw bad("mean|none");
    } else if (option == "fz-threshold") {
        double n = parseNumber(option, value);
        if (n < 0) throw bad("newtons >= 0");
        fz_threshold_n = n;
    } else {
        throw AnalysisError("unknown convention option --" + option);
    }
}

Conventions Conventions::fromDescription(const std::vector<std::pair<std::string, std::string>>& d) {
    Conventions c;
    auto strip = [](std::string v, const std::string& suffix) {
        if (v.size() > suffix.size() && v.compare(v.size() - suffix.size(), suffix.size(), suffix) == 0)
            v.resize(v.size() - suffix.size());
        return v;
    };
    for (const auto& [k, v] : d) {
        if (k == "preset") {
            c.preset = v;
        } else if (k == "welch_window" || k == "welch_scaling") {
            continue;  // fixed: Hann, density
        } else if (k == "fz_threshold") {
            // "5 % body weight, else 20 N"
            const auto pct = v.find(" %");
            const auto els = v.find("else ");
            if (pct == std::string::npos || els == std::string::npos)
                throw AnalysisError("fz_threshold: cannot read '" + v + "'");
            c.fz_threshold_fraction = std::stod(v.substr(0, pct)) / 100.0;
            c.fz_threshold_n = std::stod(strip(v.substr(els + 5), " N"));
        } else {
            std::string name = k;
            for (char& ch : name)
                if (ch == '_') ch = '-';
            std::string val = strip(strip(strip(v, " Hz"), " s"), " m");
            if (val == "none" && (name == "lowpass" || name == "resample"))
                val = "0";  // "none" is a value of others
            if (name == "band") {
                const auto colon = val.find(':');
                if (colon != std::string::npos && val.substr(colon + 1) == "nyquist")
                    val = val.substr(0, colon) + ":0";
            }
            const auto names = optionNames();
            if (std::find(names.begin(), names.end(), name) == names.end()) continue;
            c.set(name, val);
        }
    }
    return c;
}

std::vector<std::pair<std::string, std::string>> Conventions::describe() const {
    std::string nfft = welch_nfft == 0 ? "segment" : welch_nfft < 0 ? "signal" : std::to_string(welch_nfft);
    return {
        {"preset", preset},
        {"ellipse", toString(ellipse)},
        {"velocity_divisor", velocity_divisor_ddof == 0 ? "n" : "n-1"},
        {"moments_ddof", std::to_string(moments_ddof)},
        {"welch_segment", welch_segment_s > 0 ? fmt(welch_segment_s) + " s" : "half"},
        {"welch_overlap", fmt(welch_overlap)},
        {"welch_nfft", nfft},
        {"welch_window", "hann"},
        {"welch_scaling", "density"},
        {"detrend", toString(detrend)},
        {"band", fmt(band_min_hz) + ":" + (band_max_hz > 0 ? fmt(band_max_hz) : std::string("nyquist"))},
        {"spectral_integration", toString(integration)},
        {"lowpass", lowpass_hz > 0 ? fmt(lowpass_hz) + " Hz" : "none"},
        {"resample", resample_hz > 0 ? fmt(resample_hz) + " Hz" : "none"},
        {"trim", fmt(trim_s) + " s"},
        {"resample_method", toString(resample_method)},
        {"lowpass_design", toString(lowpass_design)},
        {"centre", toString(centre)},
        {"power_quantile", toString(power_quantile)},
        {"fractal_dimension", toString(fractal_dimension)},
        {"mean_frequency_divisor", mean_frequency_ddof < 0    ? "velocity"
                                   : mean_frequency_ddof == 0 ? "n"
                                                              : "n-1"},
        {"area_rate_divisor", area_rate_ddof == 0 ? "n" : "n-1"},
        {"sda_regions", toString(sda_regions)},
        {"sda_diffusion", toString(sda_diffusion)},
        {"sda_critical", toString(sda_critical)},
        {"sway_density_radius", fmt(sway_density_radius_m) + " m"},
        {"duration_limits", toString(duration_limits)},
        {"com_method", toString(com_method)},
        {"anthropometry", toString(anthropometry)},
        {"force_offset", toString(force_offset)},
        {"fz_threshold",
         fmt(fz_threshold_fraction * 100) + " % body weight, else " + fmt(fz_threshold_n) + " N"},
    };
}

std::vector<std::string> Conventions::differences(const Conventions& o,
                                                  const std::vector<std::string>& except) const {
    const auto a = describe(), b = o.describe();
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].second != b[i].second && std::find(except.begin(), except.end(), a[i].first) == except.end())
            out.push_back(a[i].first);
    return out;
}

bool Conventions::sameMeasureConventions(const Conventions& o) const {
    auto a = describe();
    auto b = o.describe();
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].first == "preset" || a[i].first == "com_method" || a[i].first == "anthropometry") continue;
        if (a[i].second != b[i].second) return false;
    }
    return true;
}

}  // namespace swaylab
