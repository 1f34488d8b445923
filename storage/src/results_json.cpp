#include "swaylab/storage/results_json.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include "swaylab/storage/results_text.h"

namespace swaylab {

QJsonObject trialResultJson(const QString& input, const QString& sha256, const TrialResult& r) {
    // The one JSON writer is results_text.cpp; Qt callers get its document as an object.
    const std::string text = trialResultJsonText(input.toStdString(), sha256.toStdString(), r, 0);
    return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

namespace {
Text textFrom(const QJsonValue& v) {
    if (v.isString()) return Text(v.toString().toStdString());
    const QJsonObject o = v.toObject();
    Text t;
    t.code = o.value("code").toString().toStdString();
    for (const QJsonValue& a : o.value("args").toArray()) t.args.push_back(textFrom(a));
    return t;
}
}  // namespace

Text textFromJson(const std::string& json) {
    QJsonParseError err{};
    const QByteArray bytes = QByteArray::fromStdString(json);
    const QJsonDocument doc = QJsonDocument::fromJson("[" + bytes + "]", &err);
    if (err.error != QJsonParseError::NoError || !doc.isArray() || doc.array().size() != 1) return Text(json);
    const QJsonValue v = doc.array().at(0);
    return v.isObject() && v.toObject().contains("code") ? textFrom(v)
           : v.isString()                                ? textFrom(v)
                                                         : Text(json);
}

QString fileSha256(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QCryptographicHash h(QCryptographicHash::Sha256);
    if (!h.addData(&f)) return {};
    return QString::fromLatin1(h.result().toHex());
}

}  // namespace swaylab
