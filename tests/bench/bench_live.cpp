// Live acquisition as the workstation runs it: the simulator (1000 Hz plate + 200 Hz IMU, real-time
// pacing) → worker thread → ring buffer → AcquisitionSession (30 Hz drain) → LiveView (60-s window,
// coalesced replots) on the offscreen platform. Reports drops, the replot rate and the GUI thread's
// CPU time. Usage: bench_live [seconds, default 600] [plate Hz, default 1000] [IMU Hz, default 200]
#include <time.h>

#include <QApplication>
#include <QTimer>
#include <cstdio>
#include <cstdlib>

#include "swaylab/devices/simulator_device.h"
#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/live_view.h"

namespace {
double threadCpuSeconds() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const double seconds = argc > 1 ? std::atof(argv[1]) : 600.0;
    swaylab::SimulationParams p;
    p.duration_s = seconds + 5;
    p.fp_rate_hz = argc > 2 ? std::atof(argv[2]) : 1000.0;
    p.imu_rate_hz = argc > 3 ? std::atof(argv[3]) : 200.0;
    swaylab::AcquisitionSession session;
    swaylab::LiveView view;
    view.resize(1200, 600);
    view.show();
    view.attach(&session);
    session.start(std::make_unique<swaylab::SimulatorDevice>(p, swaylab::SimulatorDevice::Pacing::RealTime));
    const double cpu0 = threadCpuSeconds();
    QTimer::singleShot(static_cast<int>(seconds * 1000), &app, [&] {
        const double cpu = threadCpuSeconds() - cpu0;
        const auto samples = session.recording().samples();
        const auto imu = session.recording().imu ? session.recording().imu->size() : 0;
        std::printf("live %.0f s: plate %.0f Hz, IMU %.0f Hz\n", seconds, p.fp_rate_hz, p.imu_rate_hz);
        std::printf("  plate samples %zu (expected ~%.0f), IMU samples %zu, dropped %llu\n", samples,
                    seconds * p.fp_rate_hz, imu, static_cast<unsigned long long>(session.droppedSamples()));
        std::printf("  replots %llu = %.1f per second; drains %llu\n",
                    static_cast<unsigned long long>(view.replots()),
                    static_cast<double>(view.replots()) / seconds,
                    static_cast<unsigned long long>(session.drains()));
        std::printf("  GUI thread CPU %.2f s = %.1f %% of one core\n", cpu, 100.0 * cpu / seconds);
        session.stop();
        app.quit();
    });
    return app.exec();
}
