#include "swaylab/ui/measure_text.h"

#include <QCoreApplication>
#include <map>

namespace swaylab {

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
