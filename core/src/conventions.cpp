#include "swaylab/core/conventions.h"
#include <algorithm>

#include <charconv>
#include <cmath>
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
    return s == SpectralIntegration::Sum ? "sum" : "trapezoid";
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

std::vector<std::string> Conventions::presetNames() {
    return {"bds", "prieto1996"};
}

Conventions Conventions::fromPreset(const std::string& name) {
    if (name == "bds") return preset_bds();
    if (name == "prieto1996") return preset_prieto1996();
    throw AnalysisError("--preset: expected bds|prieto1996, got '" + name + "'");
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
        if (value == "sum")
            integration = SpectralIntegration::Sum;
        else if (value == "trapezoid")
            integration = SpectralIntegration::Trapezoid;
        else
            throw bad("sum|trapezoid");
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
            std::string val = strip(strip(v, " Hz"), " s");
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
        {"com_method", toString(com_method)},
        {"anthropometry", toString(anthropometry)},
        {"force_offset", toString(force_offset)},
        {"fz_threshold",
         fmt(fz_threshold_fraction * 100) + " % body weight, else " + fmt(fz_threshold_n) + " N"},
    };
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
