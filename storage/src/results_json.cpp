#include "swaylab/storage/results_json.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>

#include "swaylab/storage/results_text.h"

namespace swaylab {

QJsonObject trialResultJson(const QString& input, const QString& sha256, const TrialResult& r) {
    // The one JSON writer is results_text.cpp; Qt callers get its document as an object.
    const std::string text = trialResultJsonText(input.toStdString(), sha256.toStdString(), r, 0);
    return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

QString fileSha256(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QCryptographicHash h(QCryptographicHash::Sha256);
    if (!h.addData(&f)) return {};
    return QString::fromLatin1(h.result().toHex());
}

}  // namespace swaylab
