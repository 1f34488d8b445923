#pragma once
// Human names of measure ids and their display units (SI inside; mm or cm on screen and in reports).
#include <QDate>
#include <QString>
#include <QStringList>
#include <string>
#include <vector>

#include "swaylab/core/quality.h"

namespace swaylab {

struct DisplayValue {
    double value = 0;
    QString unit;
};

/// "eo-firm" → "Eyes open, firm surface" (translated); an unknown condition as it is; none →
/// "No condition".
QString conditionLabel(const QString& condition);
/// The condition ids SwayLab knows (in a clinician's order), for choosing one.
QStringList knownConditions();
/// A trial's status (complete, aborted, recovered, flagged), review state (pending, accepted,
/// rejected), the import protocol or an ellipse convention, in words (translated); anything else as
/// it is.
QString termLabel(const QString& term);
/// Where a quality flag's samples are, for a clinician: "10.0–11.0 s, 20.0 s, …" (the first three
/// stretches, a stretch under 0.1 s by its start; the locale's numbers).
QString flagPlaces(const std::vector<TimeSpan>& spans);
/// "at <places>", for the longest valid stretch "left out: <places>"; empty without places.
QString flagWhere(const std::string& id, const std::vector<TimeSpan>& spans);
/// A quality warning with where its samples are: "⚠ <message> (at <places>)", for the longest
/// valid stretch "(left out: <places>)"; without places, as the message says.
QString flagWithPlaces(const std::string& id, const QString& message, const std::vector<TimeSpan>& spans);
/// "cop.mean_velocity.ap" → "COP mean velocity (AP)": the catalog's label (measure_catalog.h),
/// translated, with the signal and the axis.
QString measureName(const std::string& id);
/// A COM method id in words: "ip_filter" → "pendulum filter" (translated).
QString comMethodLabel(const std::string& method);
/// A limits-of-stability direction id in words: "forward_right" → "forward right" (translated).
QString losDirectionLabel(const std::string& direction);
/// A quality message or a null reason in the user's language: its template translated by its code
/// (core/text.h), coded arguments translated too, numbers in the locale's format; a plain text (an
/// older file's English, a reader's error) as it is.
QString qualityText(const Text& text);
/// A date in words in the user's locale, without the weekday ("5 May 1950", "5 maggio 1950").
QString dateInWords(const QDate& d);
/// A number in the user's locale (decimal comma in Italian), without group separators (so that a
/// copied table pastes into that locale's spreadsheet as numbers).
QString localNumber(double v, char format = 'g', int precision = 6);
/// SI value and unit → display value and unit: lengths in mm or cm (`cm`), areas in mm² or cm²,
/// velocities in mm/s or cm/s; angles in degrees; others unchanged.
DisplayValue displayValue(double si, const std::string& unit, bool cm);

}  // namespace swaylab
