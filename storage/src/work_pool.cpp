#include "swaylab/storage/work_pool.h"

#include <QThread>
#include <QThreadPool>

namespace swaylab {

namespace {
struct WorkPool : QThreadPool {
    WorkPool() {
        setObjectName(QStringLiteral("swaylab-work"));
        setMaxThreadCount(QThread::idealThreadCount());
        // Idle threads stay: one ending (after Qt's default 30 s) while another thread forks to
        // check an HDF5 file in a child (storage/hdf5_common.cpp) could leave the child a lock held
        // by the exiting thread, and the check hung until its 30-s limit (seen under ASan).
        setExpiryTimeout(-1);
    }
};
}  // namespace

QThreadPool* workPool() {
    static WorkPool pool;
    return &pool;
}

}  // namespace swaylab
