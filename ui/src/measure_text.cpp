#include "swaylab/ui/measure_text.h"

#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>
#include <QStringList>
#include <map>
#include <vector>

#include "swaylab/core/quality.h"

namespace swaylab {

QString localNumber(double v, char format, int precision) {
    QLocale l;
    l.setNumberOptions(QLocale::OmitGroupSeparator);
    return l.toString(v, format, precision);
}

namespace {
// The texts of quality_text (core/quality.h), marked for translation; the tests check that every
// one of core's texts is here and translated.
constexpr const char* kQualityTexts[] = {
    QT_TRANSLATE_NOOP("Quality", "no samples"),
    QT_TRANSLATE_NOOP("Quality", "no sample rate"),
    QT_TRANSLATE_NOOP("Quality", "channels differ in length"),
    QT_TRANSLATE_NOOP("Quality", "%1 sample(s) with NaN or infinite values (masked)"),
    QT_TRANSLATE_NOOP("Quality", "%1 row(s) where every channel is exactly zero (dropped packets, masked)"),
    QT_TRANSLATE_NOOP("Quality", "%1 sample(s) pinned at a channel's extreme value (amplifier saturation?)"),
    QT_TRANSLATE_NOOP("Quality",
                      "%1 sample(s) with vertical force below %2 N (off the plate or stepping; COP masked)"),
    QT_TRANSLATE_NOOP("Quality", "%1 masked sample(s) in gaps <= %2 s linearly interpolated"),
    QT_TRANSLATE_NOOP("Quality", "no valid sample"),
    QT_TRANSLATE_NOOP("Quality", "analysis restricted to the longest valid stretch %1–%2 s"),
    QT_TRANSLATE_NOOP("Quality", "nothing left after trimming"),
    QT_TRANSLATE_NOOP("Quality", "analysed part lasts %1 s: some measures are null"),
    QT_TRANSLATE_NOOP("Quality", "--lowpass %1 Hz must be below 0.45·fs = %2 Hz"),
    QT_TRANSLATE_NOOP("Quality", "IMU mounting tilt corrected: %1° forward, %2° right"),
    QT_TRANSLATE_NOOP("Quality", "IMU not analysed: %1"),
    QT_TRANSLATE_NOOP(
        "Quality",
        "horizontal force offset removed before the force-based COM estimates: %1 N ap, %2 N ml "
        "(the mean reaction force over the analysed part)"),
    QT_TRANSLATE_NOOP("Quality", "%1 COM sample(s) at the edges are less reliable (%2)"),
    QT_TRANSLATE_NOOP("Quality",
                      "COM %1 implausible: its %2 range %3 mm is more than twice the COP's (%4 mm); the "
                      "integrated horizontal force drifted"),
    QT_TRANSLATE_NOOP("Quality",
                      "COM %1 implausible: its %2 range %3 mm is more than twice the COP's (%4 mm); the "
                      "integrated horizontal force drifted (--force-offset mean removes an offset)"),
    QT_TRANSLATE_NOOP("Quality",
                      "%1 duplicate or backward time stamp(s); samples taken as uniform at the nominal rate"),
    QT_TRANSLATE_NOOP("Quality", "%1 sampling interval(s) off the nominal 1/fs by more than 10 %"),
    QT_TRANSLATE_NOOP("Quality", "no force-plate or COP data in this recording"),
    QT_TRANSLATE_NOOP("Quality", "no valid sample (no load on the plate, or all values invalid)"),
    QT_TRANSLATE_NOOP("Quality", "trial too short for --trim %1 s"),
    QT_TRANSLATE_NOOP("Quality", "trial too short"),
    QT_TRANSLATE_NOOP("Quality", "trial too short: %1 s < %2 s"),
    QT_TRANSLATE_NOOP("Quality", "trial too short for a spectrum: %1 s < %2 s"),
    QT_TRANSLATE_NOOP("Quality", "trial too short for diffusion analysis: %1 s < %2 s"),
    QT_TRANSLATE_NOOP("Quality", "IMU trial too short: %1 s"),
    QT_TRANSLATE_NOOP("Quality", "body height unknown: give --height-cm"),
    QT_TRANSLATE_NOOP("Quality", "COM method %1 needs an IMU"),
    QT_TRANSLATE_NOOP("Quality", "COM method %1 needs horizontal forces and body mass"),
    QT_TRANSLATE_NOOP("Quality", "not finite"),
    QT_TRANSLATE_NOOP("Quality", "zero mean distance (constant signal)"),
    QT_TRANSLATE_NOOP("Quality", "degenerate path (constant signal)"),
    QT_TRANSLATE_NOOP("Quality", "constant signal: no spectrum"),
    QT_TRANSLATE_NOOP("Quality", "no power in the band (constant signal)"),
    QT_TRANSLATE_NOOP("Quality", "no spectrum"),
    QT_TRANSLATE_NOOP("Quality", "non-finite COM"),
    QT_TRANSLATE_NOOP("Quality", "degenerate diffusion plot (constant signal or too few lags)"),
    QT_TRANSLATE_NOOP("Quality", "no cue for this direction"),
    QT_TRANSLATE_NOOP("Quality", "recording too short or without a sample rate"),
    QT_TRANSLATE_NOOP("Quality", "cue outside the recording"),
    QT_TRANSLATE_NOOP("Quality", "no movement toward the target within the window"),
    QT_TRANSLATE_NOOP("Quality", "the first movement did not approach the target"),
    QT_TRANSLATE_NOOP("Quality", "IMU: too few samples or no sample rate"),
    QT_TRANSLATE_NOOP("Quality", "IMU: accelerometer channels differ in length"),
    QT_TRANSLATE_NOOP("Quality", "IMU: gyroscope channels differ in length"),
    QT_TRANSLATE_NOOP("Quality", "IMU: sensor height must be > 0.1 m"),
    QT_TRANSLATE_NOOP(
        "Quality", "IMU: mean acceleration %1 m/s² is far from gravity (sensor not static, or not in m/s²)"),
    QT_TRANSLATE_NOOP("Quality", "height %1 m is outside 0.5–2.5 m"),
    QT_TRANSLATE_NOOP("Quality", "mass %1 kg is outside 10–300 kg"),
};

// One text as a pattern: its literal parts escaped, each %n a lazy group; which n each group is.
struct QualityPattern {
    const char* text;
    QRegularExpression re;
    std::vector<int> arg;  // group g holds %arg[g]
};
const std::vector<QualityPattern>& qualityPatterns() {
    static const std::vector<QualityPattern> all = [] {
        std::vector<QualityPattern> v;
        for (const char* t : kQualityTexts) {
            const QString s = QString::fromUtf8(t);
            QString re = QStringLiteral("^");
            std::vector<int> arg;
            qsizetype lit = 0;
            for (qsizetype i = 0; i + 1 < s.size(); ++i)
                if (s[i] == '%' && s[i + 1] >= '1' && s[i + 1] <= '9') {
                    re += QRegularExpression::escape(s.mid(lit, i - lit)) + QStringLiteral("(.*?)");
                    arg.push_back(s[i + 1].unicode() - '0');
                    lit = i + 2;
                    ++i;
                }
            re += QRegularExpression::escape(s.mid(lit)) + QStringLiteral("$");
            v.push_back({t, QRegularExpression(re, QRegularExpression::DotMatchesEverythingOption), arg});
        }
        return v;
    }();
    return all;
}

// A number as core wrote it ("26.58", "100", "-0.125") in the locale's format, with as many
// decimals; anything else (a word, an exponent) unchanged.
QString localisedArgument(const QString& a) {
    static const QRegularExpression num(QStringLiteral("^-?[0-9]+(\\.[0-9]+)?$"));
    const auto m = num.match(a);
    if (!m.hasMatch()) return a;
    const qsizetype dot = a.indexOf('.');
    if (dot < 0) return QLocale().toString(a.toLongLong());
    return localNumber(a.toDouble(), 'f', static_cast<int>(a.size() - dot - 1));
}
}  // namespace

QString qualityText(const std::string& message) {
    const QString msg = QString::fromStdString(message);
    for (const auto& p : qualityPatterns()) {
        const auto m = p.re.match(msg);
        if (!m.hasMatch()) continue;
        QString out = QCoreApplication::translate("Quality", p.text);
        // Substitute all at once (an argument may itself contain "%2").
        QString result;
        for (qsizetype i = 0; i < out.size(); ++i) {
            if (out[i] == '%' && i + 1 < out.size() && out[i + 1] >= '1' && out[i + 1] <= '9') {
                const int n = out[i + 1].unicode() - '0';
                for (std::size_t g = 0; g < p.arg.size(); ++g)
                    if (p.arg[g] == n) {
                        // An argument that is itself one of the texts (the reason in "IMU not
                        // analysed: %1") is translated too; a number goes into the locale's format.
                        const QString a = m.captured(static_cast<int>(g) + 1);
                        const QString inner = qualityText(a.toStdString());
                        result += inner != a ? inner : localisedArgument(a);
                    }
                ++i;
            } else {
                result += out[i];
            }
        }
        return result;
    }
    return msg;
}

namespace {
// The translated label of `key` in `labels` (texts marked in `context`), else the key itself.
QString labelOf(const std::map<QString, const char*>& labels, const QString& key, const char* context) {
    const auto it = labels.find(key);
    return it == labels.end() ? key : QCoreApplication::translate(context, it->second);
}
}  // namespace

QString conditionLabel(const QString& c) {
    static const std::map<QString, const char*> labels = {
        {"eo-firm", QT_TRANSLATE_NOOP("Report", "Eyes open, firm surface")},
        {"ec-firm", QT_TRANSLATE_NOOP("Report", "Eyes closed, firm surface")},
        {"eo-foam", QT_TRANSLATE_NOOP("Report", "Eyes open, foam surface")},
        {"ec-foam", QT_TRANSLATE_NOOP("Report", "Eyes closed, foam surface")},
        {"tandem-eo", QT_TRANSLATE_NOOP("Report", "Tandem stance, eyes open")},
        {"single-leg-left", QT_TRANSLATE_NOOP("Report", "Single-leg stance, left")},
        {"single-leg-right", QT_TRANSLATE_NOOP("Report", "Single-leg stance, right")},
        {"los", QT_TRANSLATE_NOOP("Report", "Limits of stability")}};
    return labelOf(labels, c, "Report");
}

QString termLabel(const QString& term) {
    static const std::map<QString, const char*> labels = {
        {"complete", QT_TRANSLATE_NOOP("Review", "complete")},
        {"aborted", QT_TRANSLATE_NOOP("Review", "aborted")},
        {"recovered", QT_TRANSLATE_NOOP("Review", "recovered after a crash")},
        {"flagged", QT_TRANSLATE_NOOP("Review", "flagged")},
        {"pending", QT_TRANSLATE_NOOP("Review", "pending")},
        {"accepted", QT_TRANSLATE_NOOP("Review", "accepted")},
        {"rejected", QT_TRANSLATE_NOOP("Review", "rejected")},
        {"import", QT_TRANSLATE_NOOP("Review", "imported")},
        {"prediction", QT_TRANSLATE_NOOP("Review", "prediction")},  // the ellipse conventions
        {"confidence", QT_TRANSLATE_NOOP("Review", "confidence")},
        {"chi2", QT_TRANSLATE_NOOP("Review", "χ²")}};
    return labelOf(labels, term, "Review");
}

QString measureName(const std::string& id) {
    static const std::map<std::string, const char*> names = {
        {"mean_distance", QT_TRANSLATE_NOOP("Measures", "mean distance")},
        {"rms", QT_TRANSLATE_NOOP("Measures", "RMS distance")},
        {"range", QT_TRANSLATE_NOOP("Measures", "range")},
        {"path_length", QT_TRANSLATE_NOOP("Measures", "path length")},
        {"mean_velocity", QT_TRANSLATE_NOOP("Measures", "mean velocity")},
        {"mean_frequency", QT_TRANSLATE_NOOP("Measures", "mean frequency")},
        {"ellipse_area_95", QT_TRANSLATE_NOOP("Measures", "95 % ellipse area")},
        {"circle_area_95", QT_TRANSLATE_NOOP("Measures", "95 % circle area")},
        {"sway_area_rate", QT_TRANSLATE_NOOP("Measures", "sway area per second")},
        {"fractal_dimension", QT_TRANSLATE_NOOP("Measures", "fractal dimension")},
        {"total_power", QT_TRANSLATE_NOOP("Measures", "total power")},
        {"f50", QT_TRANSLATE_NOOP("Measures", "median frequency (F50)")},
        {"f95", QT_TRANSLATE_NOOP("Measures", "95 % power frequency (F95)")},
        {"centroid_frequency", QT_TRANSLATE_NOOP("Measures", "centroidal frequency")},
        {"frequency_dispersion", QT_TRANSLATE_NOOP("Measures", "frequency dispersion")},
        {"mean_power_frequency", QT_TRANSLATE_NOOP("Measures", "mean power frequency")},
        {"equilibrium_score", QT_TRANSLATE_NOOP("Measures", "equilibrium score")},
        {"reaction_time", QT_TRANSLATE_NOOP("Measures", "reaction time")},
        {"movement_velocity", QT_TRANSLATE_NOOP("Measures", "movement velocity")},
        {"endpoint_excursion", QT_TRANSLATE_NOOP("Measures", "endpoint excursion")},
        {"maximum_excursion", QT_TRANSLATE_NOOP("Measures", "maximum excursion")},
        {"directional_control", QT_TRANSLATE_NOOP("Measures", "directional control")},
        {"sda_short_diffusion", QT_TRANSLATE_NOOP("Measures", "short-term diffusion coefficient")},
        {"sda_long_diffusion", QT_TRANSLATE_NOOP("Measures", "long-term diffusion coefficient")},
        {"sda_critical_time", QT_TRANSLATE_NOOP("Measures", "critical time (diffusion)")},
        {"sda_critical_msd", QT_TRANSLATE_NOOP("Measures", "critical mean square displacement")},
        {"sda_short_scaling", QT_TRANSLATE_NOOP("Measures", "short-term scaling exponent")},
        {"sda_long_scaling", QT_TRANSLATE_NOOP("Measures", "long-term scaling exponent")},
        {"acc_rms", QT_TRANSLATE_NOOP("Measures", "RMS acceleration")},
        {"jerk", QT_TRANSLATE_NOOP("Measures", "jerk")},
        {"sway_angle_rms", QT_TRANSLATE_NOOP("Measures", "RMS sway angle")},
        {"sway_angle_range", QT_TRANSLATE_NOOP("Measures", "sway angle range")},
    };
    // signal . name [. axis]
    std::string rest = id, signal, axis;
    const auto dot = rest.find('.');
    if (dot != std::string::npos) signal = rest.substr(0, dot), rest = rest.substr(dot + 1);
    for (const char* ax : {".ap", ".ml"}) {
        const std::string a = ax;
        if (rest.size() > a.size() && rest.compare(rest.size() - a.size(), a.size(), a) == 0) {
            axis = a.substr(1);
            rest = rest.substr(0, rest.size() - a.size());
        }
    }
    std::string last = rest;
    const auto d2 = rest.rfind('.');
    if (d2 != std::string::npos) last = rest.substr(d2 + 1);
    const auto it = names.find(last);
    QString name = it != names.end() ? QCoreApplication::translate("Measures", it->second)
                                     : QString::fromStdString(last).replace('_', ' ');
    QString sig = QString::fromStdString(signal).toUpper();
    if (signal.rfind("com_", 0) == 0)
        sig = QStringLiteral("COM (%1)").arg(QString::fromStdString(signal.substr(4)));
    if (signal == "isway") sig = QStringLiteral("ISway");
    if (signal == "imu") sig = QStringLiteral("IMU");
    if (signal == "los")
        sig = QStringLiteral("LOS %1").arg(
            QString::fromStdString(rest.substr(0, rest.find('.'))).replace('_', ' '));
    QString out = sig.isEmpty() ? name : sig + ' ' + name;
    if (!axis.empty()) out += QStringLiteral(" (%1)").arg(QString::fromStdString(axis).toUpper());
    return out;
}

QString flagPlaces(const std::vector<TimeSpan>& spans) {
    QStringList at;
    const QLocale loc;
    for (std::size_t i = 0; i < spans.size() && i < 3; ++i) {
        const TimeSpan& sp = spans[i];
        at << (sp.end_s - sp.start_s < 0.1
                   ? QCoreApplication::translate("Quality", "%1 s").arg(loc.toString(sp.start_s, 'f', 1))
                   : QCoreApplication::translate("Quality", "%1–%2 s")
                         .arg(loc.toString(sp.start_s, 'f', 1), loc.toString(sp.end_s, 'f', 1)));
    }
    if (spans.size() > 3) at << QStringLiteral("…");
    return at.join(QStringLiteral(", "));
}

QString flagWhere(const std::string& id, const std::vector<TimeSpan>& spans) {
    if (spans.empty()) return {};
    return (id == "segment_analysed" ? QCoreApplication::translate("Quality", "left out: %1")
                                     : QCoreApplication::translate("Quality", "at %1"))
        .arg(flagPlaces(spans));
}

QString flagWithPlaces(const std::string& id, const QString& message, const std::vector<TimeSpan>& spans) {
    if (spans.empty()) return QCoreApplication::translate("Quality", "⚠ %1").arg(message);
    return QCoreApplication::translate("Quality", "⚠ %1 (%2)").arg(message, flagWhere(id, spans));
}

DisplayValue displayValue(double si, const std::string& unit, bool cm) {
    const double L = cm ? 100.0 : 1000.0;
    const QString l = cm ? QStringLiteral("cm") : QStringLiteral("mm");
    if (unit == "m") return {si * L, l};
    if (unit == "m^2") return {si * L * L, l + QStringLiteral("²")};
    if (unit == "m/s") return {si * L, l + QStringLiteral("/s")};
    if (unit == "m^2/s") return {si * L * L, l + QStringLiteral("²/s")};
    if (unit == "rad") return {si * 180.0 / 3.14159265358979323846, QStringLiteral("°")};
    if (unit == "rad/s") return {si * 180.0 / 3.14159265358979323846, QStringLiteral("°/s")};
    if (unit == "1") return {si, QString()};
    return {si, QString::fromStdString(unit)};
}

}  // namespace swaylab
