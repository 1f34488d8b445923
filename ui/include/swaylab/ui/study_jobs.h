#pragma once
// The study's long jobs for the GUI: importing recordings and re-analysing the study. Each runs in a
// worker (the reading and analysis on the process' thread pool), shows a progress dialog that can
// cancel, and keeps the window alive; the registry is written by the thread that owns it.
#include <QString>
#include <QStringList>

#include "swaylab/core/conventions.h"

class QWidget;

namespace swaylab {

class Study;

struct ImportRequest {
    qint64 patientId = 0;
    QStringList files;
    QStringList conditions;  // one per file ("" for none); missing entries: the file's own (or none)
    Conventions conventions;
};

/// Imports recordings as trials of a patient. Returns the number stored; `problems` lists the files
/// not imported and why (a cancel included).
int importRecordings(Study& study, const ImportRequest& request, QWidget* parent, QStringList& problems);

/// Re-analyses every trial of the study at `dir` with `conventions` (its own registry connection, in
/// a thread of its own: the per-trial work runs on the thread pool). Returns the number re-analysed;
/// `cancelled` says whether the user stopped it.
int reanalyseStudy(const QString& dir, const Conventions& conventions, QWidget* parent, QStringList& problems,
                   bool& cancelled);

}  // namespace swaylab
