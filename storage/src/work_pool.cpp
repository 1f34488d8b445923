#include "swaylab/storage/work_pool.h"

#include <QThread>
#include <QThreadPool>

namespace swaylab {

QThreadPool* workPool() {
    static QThreadPool pool;
    static const bool configured = [] {
        pool.setObjectName(QStringLiteral("swaylab-work"));
        pool.setMaxThreadCount(QThread::idealThreadCount());
        return true;
    }();
    (void)configured;
    return &pool;
}

}  // namespace swaylab
