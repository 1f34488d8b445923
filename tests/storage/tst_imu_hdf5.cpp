// IMU recordings in the APDM-style HDF5 layout, written here with the HDF5 C API as a fixture.
#include <hdf5.h>

#include <QTemporaryDir>
#include <QtTest>

#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"
#include "swaylab/devices/reader.h"
#include "swaylab/storage/trial_file.h"

using namespace swaylab;

namespace {
void writeMatrix(hid_t g, const char* name, const std::vector<double>& v, hsize_t cols) {
    const hsize_t dims[2] = {v.size() / cols, cols};
    const hid_t sp = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
    const hid_t d = H5Dcreate2(g, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(d);
    H5Sclose(sp);
}
// Sensor frame x = ap, y = ml, z = down (right-handed); ω in sensor axes.
void writeApdm(const std::string& path, const ImuData& m, bool withAcc = true) {
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t s = H5Gcreate2(f, "/Sensors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t g = H5Gcreate2(f, "/Sensors/1234", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<double> acc, gyr, t;
    for (std::size_t i = 0; i < m.size(); ++i) {
        acc.insert(acc.end(), {m.acc_ap[i], m.acc_ml[i], -m.acc_v[i]});
        // ω_ap = θ̇_ml, ω_ml = −θ̇_ap, ω_down = −yaw rate.
        gyr.insert(gyr.end(), {m.gyro_ml[i], -m.gyro_ap[i], -m.gyro_v[i]});
        t.push_back(1.7e15 + static_cast<double>(i) * 1e6 / m.fs);
    }
    if (withAcc) writeMatrix(g, "Accelerometer", acc, 3);
    writeMatrix(g, "Gyroscope", gyr, 3);
    writeMatrix(g, "Time", t, 1);
    H5Gclose(g);
    H5Gclose(s);
    H5Fclose(f);
}
}  // namespace

class TestImuHdf5 : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { registerStorageReaders(); }
    void roundTripAndAnalysis() {
        QTemporaryDir dir;
        SimulationParams p;
        p.duration_s = 30;
        p.imu_rate_hz = 128;
        const Recording sim = simulate(p);
        const std::string path = dir.filePath("opal.h5").toStdString();
        writeApdm(path, *sim.imu);
        const Recording r = readRecording(path);  // auto-detected among the HDF5 kinds
        QVERIFY(r.imu);
        QCOMPARE(r.imu->fs, 128.0);
        QCOMPARE(r.imu->size(), sim.imu->size());
        for (std::size_t i = 0; i < r.imu->size(); i += 97) {
            QCOMPARE(r.imu->acc_ap[i], sim.imu->acc_ap[i]);
            QCOMPARE(r.imu->acc_v[i], sim.imu->acc_v[i]);
            QCOMPARE(r.imu->gyro_ap[i], sim.imu->gyro_ap[i]);
            QCOMPARE(r.imu->gyro_ml[i], sim.imu->gyro_ml[i]);
        }
        AnalysisOptions o;
        o.height_m = p.height_m;
        const TrialResult res = analyze(r, o);
        QVERIFY(res.measures.value("imu.sway_angle_rms.ap"));
        QVERIFY(!res.measures.value("cop.rms"));  // no plate: null with a reason
    }
    // The fixture in a frame of its own, not the reader's default: a sensor worn with x up, y to the
    // subject's left and z backwards (a right-handed frame: up × left = back), its axes written here
    // from the body's by hand. Read with --imu-axes -z,-y,+x it must give the body's channels and the
    // simulator's true sway angle: an axis or sign error in the reader's mapping shows.
    void anotherMountingGivesTheTrueAngle() {
        QTemporaryDir dir;
        SimulationParams p;
        p.duration_s = 40;
        p.imu_rate_hz = 128;
        p.seed = 3;
        const Recording sim = simulate(p);
        const ImuData& m = *sim.imu;
        const std::string path = dir.filePath("up-left-back.h5").toStdString();
        {
            const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
            const hid_t s = H5Gcreate2(f, "/Sensors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            const hid_t g = H5Gcreate2(f, "/Sensors/77", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            std::vector<double> acc, gyr, t;
            for (std::size_t i = 0; i < m.size(); ++i) {
                // Specific force: up = acc_v, left = −acc_ml, back = −acc_ap. Angular velocity in
                // (forward, right, down) is (θ̇_ml, −θ̇_ap, −yaw rate): up = yaw rate, left = θ̇_ap,
                // back = −θ̇_ml.
                acc.insert(acc.end(), {m.acc_v[i], -m.acc_ml[i], -m.acc_ap[i]});
                gyr.insert(gyr.end(), {m.gyro_v[i], m.gyro_ap[i], -m.gyro_ml[i]});
                t.push_back(1.7e15 + static_cast<double>(i) * 1e6 / m.fs);
            }
            writeMatrix(g, "Accelerometer", acc, 3);
            writeMatrix(g, "Gyroscope", gyr, 3);
            writeMatrix(g, "Time", t, 1);
            H5Gclose(g), H5Gclose(s), H5Fclose(f);
        }
        const Recording r = readImuHdf5(path, "-z,-y,+x");
        QVERIFY(r.imu && r.imu->hasGyro());
        for (std::size_t i = 0; i < m.size(); i += 101) {
            QCOMPARE(r.imu->acc_ap[i], m.acc_ap[i]);
            QCOMPARE(r.imu->acc_ml[i], m.acc_ml[i]);
            QCOMPARE(r.imu->acc_v[i], m.acc_v[i]);
            QCOMPARE(r.imu->gyro_ap[i], m.gyro_ap[i]);
            QCOMPARE(r.imu->gyro_ml[i], m.gyro_ml[i]);
        }
        AnalysisOptions o;
        o.height_m = p.height_m;
        o.imu_height_m = p.imu_height_m > 0 ? p.imu_height_m : 0.53 * p.height_m;
        const TrialResult res = analyze(r, o);
        QVERIFY(res.imu);
        // The fused angle against the truth, both about their means, 2 s edges left out.
        double ea = 0, em = 0, ma = 0, mm = 0, ta = 0, tm = 0;
        const std::size_t n = res.imu->theta_ap.size(), edge = 2 * 128;
        for (std::size_t i = edge; i + edge < n; ++i)
            ma += res.imu->theta_ap[i], mm += res.imu->theta_ml[i], ta += sim.truth_theta_ap[i],
                tm += sim.truth_theta_ml[i];
        const double k = static_cast<double>(n - 2 * edge);
        ma /= k, mm /= k, ta /= k, tm /= k;
        for (std::size_t i = edge; i + edge < n; ++i) {
            ea += std::pow(res.imu->theta_ap[i] - ma - (sim.truth_theta_ap[i] - ta), 2);
            em += std::pow(res.imu->theta_ml[i] - mm - (sim.truth_theta_ml[i] - tm), 2);
        }
        const double ap = std::sqrt(ea / k) * 180 / 3.14159265358979323846,
                     ml = std::sqrt(em / k) * 180 / 3.14159265358979323846;
        qInfo("sway angle RMS error vs truth, mounted up-left-back: ap %.4f°, ml %.4f°", ap, ml);
        QVERIFY(ap < 0.05 && ml < 0.05);
    }
    void errorsNameTheDataset() {
        QTemporaryDir dir;
        SimulationParams p;
        p.duration_s = 2;
        const std::string path = dir.filePath("bad.h5").toStdString();
        writeApdm(path, *simulate(p).imu, false);
        try {
            readRecording(path);
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("/Sensors/1234/Accelerometer"), e.what());
        }
        const std::string ok = dir.filePath("ok.h5").toStdString();
        writeApdm(ok, *simulate(p).imu);
        QVERIFY_THROWS_EXCEPTION(ReadError, readImuHdf5(ok, "+x,+y,+z"));  // left-handed
        QVERIFY_THROWS_EXCEPTION(ReadError, readImuHdf5(ok, "+x,+x,-z"));
        QVERIFY(readImuHdf5(ok, "-z,+y,-x").imu);  // another right-handed mapping is accepted
        QVERIFY_THROWS_EXCEPTION(ReadError, readImuHdf5(ok, "-z,+y,+x"));  // and its mirror image is not
    }
};

QTEST_APPLESS_MAIN(TestImuHdf5)
#include "tst_imu_hdf5.moc"
