#pragma once
// The one pool of worker threads for SwayLab's own work: re-analysis, imports, the analysis of a
// finished trial, batch commands. It is not Qt's global pool, which Qt keeps for itself: the raster
// paint engine draws with it and waits for a free thread, so long analyses queued there froze the
// GUI's painting (a re-analysis left its progress dialog unpainted, its Cancel unreachable).
class QThreadPool;

namespace swaylab {

/// As many threads as the machine's cores (QThread::idealThreadCount()); created on first use.
QThreadPool* workPool();

}  // namespace swaylab
