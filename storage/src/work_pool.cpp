#include "swaylab/storage/work_pool.h"

#include <QThread>
#include <QThreadPool>

namespace swaylab {

QThreadPool* workPool() {
    static QThreadPool pool;
    static const bool configured = [] {
        pool.setObjectName(QStringLiteral("swaylab-work"));
        pool.setMaxThreadCount(QThread::idealThreadCount());
        // Idle threads stay: one ending (after Qt's default 30 s) while another thread forks to
        // check an HDF5 file in a child (storage/hdf5_common.cpp) could leave the child a lock held
        // by the exiting thread, and the check hung until its 30-s limit (seen under ASan).
        pool.setExpiryTimeout(-1);
        return true;
    }();
    (void)configured;
    return &pool;
}

}  // namespace swaylab
