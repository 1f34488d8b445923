#pragma once
// The JSON form of a result (the `analyze --json` contract).
#include <QJsonObject>
#include <QString>

#include "swaylab/core/analysis.h"

namespace swaylab {

/// {"input", "sha256", "software_version", "conventions", "subject", "quality", "measures"}.
QJsonObject trialResultJson(const QString& input, const QString& sha256, const TrialResult& r);
/// A text written by textJson() (results_text.h); anything else is a plain text (an older file's
/// English message).
Text textFromJson(const std::string& json);
/// SHA-256 of a file's bytes (hex), empty if unreadable.
QString fileSha256(const QString& path);

}  // namespace swaylab
