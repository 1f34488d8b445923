#pragma once
// The JSON form of a result (the `analyze --json` contract).
#include <QJsonObject>
#include <QString>

#include "swaylab/core/analysis.h"

namespace swaylab {

/// {"input", "sha256", "software_version", "conventions", "subject", "quality", "measures"}.
QJsonObject trialResultJson(const QString& input, const QString& sha256, const TrialResult& r);
/// SHA-256 of a file's bytes (hex), empty if unreadable.
QString fileSha256(const QString& path);

}  // namespace swaylab
