#include "swaylab/ui/protocol.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <algorithm>
#include <random>
#include <stdexcept>

namespace swaylab {

double Protocol::trialSeconds() const {
    if (!los) return duration_s;
    return losSettings.lead_s + 8.0 * (losSettings.window_s + losSettings.return_s);
}

namespace {
[[noreturn]] void fail(const QString& path, const QString& where, const QString& what) {
    throw std::runtime_error(QStringLiteral("%1: %2: %3").arg(path, where, what).toStdString());
}
QString text(const QJsonObject& o, const char* key, const QString& path, const QString& where,
             bool required) {
    // The user's language first (name@it), then the English text.
    const QString lang = QLocale().name().left(2);
    if (lang != QLatin1String("en")) {
        const QJsonValue t = o.value(QLatin1String(key) + QLatin1Char('@') + lang);
        if (t.isString() && !t.toString().isEmpty()) return t.toString();
    }
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) {
        if (required) fail(path, where, QStringLiteral("missing \"%1\" (text expected)").arg(key));
        return {};
    }
    if (!v.isString()) fail(path, where, QStringLiteral("\"%1\" must be text").arg(key));
    return v.toString();
}
double number(const QJsonObject& o, const char* key, double def, double lo, double hi, const QString& path,
              const QString& where) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) return def;
    if (!v.isDouble()) fail(path, where, QStringLiteral("\"%1\" must be a number").arg(key));
    const double x = v.toDouble();
    if (!(x >= lo && x <= hi))
        fail(path, where, QStringLiteral("\"%1\" = %2 is outside %3–%4").arg(key).arg(x).arg(lo).arg(hi));
    return x;
}
}  // namespace

std::vector<Protocol> loadProtocols(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) fail(path, QStringLiteral("open"), f.errorString());
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
    if (err.error != QJsonParseError::NoError)
        fail(path, QStringLiteral("byte %1").arg(err.offset), err.errorString());
    const QJsonObject root = doc.object();
    if (root.value("format").toString() != QLatin1String("swaylab-protocols"))
        fail(path, QStringLiteral("root"), QStringLiteral("\"format\" must be \"swaylab-protocols\""));
    std::vector<Protocol> out;
    const QJsonArray arr = root.value("protocols").toArray();
    for (int i = 0; i < arr.size(); ++i) {
        const QJsonObject o = arr.at(i).toObject();
        const QString where = QStringLiteral("protocols[%1]").arg(i);
        Protocol p;
        p.id = text(o, "id", path, where, true);
        const QString w = QStringLiteral("protocol \"%1\"").arg(p.id);
        p.name = text(o, "name", path, w, true);
        p.description = text(o, "description", path, w, false);
        p.los = o.value("kind").toString() == QLatin1String("los");
        p.duration_s = number(o, "duration_s", 30.0, 5.0, 600.0, path, w);
        p.repetitions = static_cast<int>(number(o, "repetitions", 1, 1, 10, path, w));
        p.randomize = o.value("randomize").toBool(false);
        const QJsonObject checks = o.value("checks").toObject();
        p.checkStepOff = checks.value("step_off").toBool(true);
        p.checkFootLift = checks.value("foot_lift").toBool(true);
        if (p.los) {
            const QJsonObject l = o.value("los").toObject();
            p.losSettings.target_percent = number(l, "target_percent", 100, 25, 120, path, w);
            p.losSettings.lead_s = number(l, "lead_s", 2, 0.5, 30, path, w);
            p.losSettings.window_s = number(l, "window_s", 8, 2, 30, path, w);
            p.losSettings.return_s = number(l, "return_s", 3, 1, 30, path, w);
        }
        const QJsonArray conds = o.value("conditions").toArray();
        if (conds.isEmpty()) fail(path, w, QStringLiteral("\"conditions\" must list at least one condition"));
        for (int j = 0; j < conds.size(); ++j) {
            const QJsonObject c = conds.at(j).toObject();
            const QString cw = QStringLiteral("%1, conditions[%2]").arg(w).arg(j);
            ProtocolCondition pc;
            pc.id = text(c, "id", path, cw, true);
            pc.label = text(c, "label", path, cw, true);
            pc.surface = text(c, "surface", path, cw, false);
            pc.vision = text(c, "vision", path, cw, false);
            pc.stance = text(c, "stance", path, cw, false);
            pc.instructions = text(c, "instructions", path, cw, true);
            pc.simModel = text(c, "sim_model", path, cw, false);
            if (pc.simModel.isEmpty()) pc.simModel = QStringLiteral("eo-firm");
            p.conditions.push_back(pc);
        }
        out.push_back(p);
    }
    if (out.empty()) fail(path, QStringLiteral("root"), QStringLiteral("no protocols"));
    return out;
}

std::vector<ProtocolStep> protocolSteps(const Protocol& p, unsigned seed) {
    std::vector<ProtocolStep> steps;
    std::mt19937 rng(seed);
    for (int r = 1; r <= p.repetitions; ++r) {
        std::vector<ProtocolCondition> block = p.conditions;
        if (p.randomize) std::shuffle(block.begin(), block.end(), rng);
        for (auto& c : block) steps.push_back({c, r});
    }
    return steps;
}

}  // namespace swaylab
