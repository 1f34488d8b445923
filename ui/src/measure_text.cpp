#include "swaylab/ui/measure_text.h"

#include <QCoreApplication>
#include <QLocale>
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
// A number as core wrote it ("26.58", "100", "-0.125") in the locale's format, with as many
// decimals; anything else (a word, an exponent) unchanged.
QString localisedArgument(const QString& a) {
    bool isNumber = !a.isEmpty();
    for (qsizetype i = 0; i < a.size() && isNumber; ++i)
        isNumber = a[i].isDigit() || (a[i] == '-' && i == 0) || (a[i] == '.' && i > 0 && a.count('.') == 1);
    if (!isNumber || a.endsWith('.')) return a;
    const qsizetype dot = a.indexOf('.');
    if (dot < 0) return QLocale().toString(a.toLongLong());
    return localNumber(a.toDouble(), 'f', static_cast<int>(a.size() - dot - 1));
}
}  // namespace

QString qualityText(const Text& t) {
    if (t.code.empty()) return QString::fromStdString(t.value);  // no code: as stored
    const char* english = englishTemplate(t.code);
    if (!english) return QString::fromStdString(t.english());  // another version's code
    const QString tpl = QCoreApplication::translate("Quality", english);
    // Substitute all at once (an argument may itself contain "%2"): a coded argument translated, a
    // number in the locale's format.
    QString out;
    for (qsizetype i = 0; i < tpl.size(); ++i) {
        if (tpl[i] == '%' && i + 1 < tpl.size() && tpl[i + 1] >= '1' && tpl[i + 1] <= '9') {
            const auto k = static_cast<std::size_t>(tpl[i + 1].unicode() - '1');
            if (k < t.args.size())
                out += t.args[k].code.empty() ? localisedArgument(QString::fromStdString(t.args[k].value))
                                              : qualityText(t.args[k]);
            ++i;
        } else {
            out += tpl[i];
        }
    }
    return out;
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
