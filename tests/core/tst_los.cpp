// Limits of stability: target geometry and the per-direction measures on a simulated directed-lean
// test whose leans (reach, reaction time, minimum-jerk movement) are known.
#include <QtTest>
#include <cmath>

#include "swaylab/core/analysis.h"
#include "swaylab/core/los.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;

class TestLos : public QObject {
    Q_OBJECT
  private slots:
    void targetsOnTheTheoreticalLimits() {
        const auto t = losTargets(LosLimits{}, 100.0);
        QCOMPARE(QString::fromStdString(t[0].id), QString("forward"));
        QCOMPARE(t[0].ap_deg, 8.0);
        QCOMPARE(t[4].ap_deg, -4.5);
        QCOMPARE(t[2].ml_deg, 8.0);
        QCOMPARE(t[6].ml_deg, -8.0);
        // Diagonal on the ellipse 8 × 8 forward: radius 8; backward: 1/sqrt(0.5/4.5² + 0.5/8²).
        QVERIFY(std::abs(t[1].limit_deg - 8.0) < 1e-12);
        QVERIFY(std::abs(t[3].limit_deg - 1.0 / std::sqrt(0.5 / (4.5 * 4.5) + 0.5 / 64.0)) < 1e-12);
        const auto h = losTargets(LosLimits{}, 75.0);
        QVERIFY(std::abs(h[0].ap_deg - 6.0) < 1e-12);
    }
    void simulatedLeansGiveTheirMeasures() {
        SimulationParams p;
        p.duration_s = 2.0 + 8 * 10.0;
        p.fp_rate_hz = 100;
        p.imu = false;
        p.seed = 7;
        const auto targets = losTargets(LosLimits{}, 100.0);
        std::vector<double> cues;
        for (int i = 0; i < 8; ++i) cues.push_back(2.0 + 10.0 * i);
        const double reach = 0.8, rt = 0.45;
        p.lean = losLeans(targets, cues, reach, rt, 6.0, 1.0);
        const Recording rec = simulate(p);
        AnalysisOptions opt;
        opt.all_com_methods = false;
        opt.conventions.detrend = Detrend::None;
        const TrialResult r = analyze(rec, opt);
        QVERIFY(!r.com.empty());
        QVERIFY(r.pendulum);
        Series ap, ml;
        comAngles(r.com.front().ap, r.com.front().ml, r.pendulum->d_m, ap, ml);
        LosOptions lo;
        const auto res = losMeasures(ap, ml, r.fs, targets, cues, lo);
        QCOMPARE(res.size(), std::size_t{8});
        for (const auto& d : res) {
            const QString id = QString::fromStdString(d.target.id);
            QVERIFY2(d.reason.english().empty(),
                     qPrintable(id + ": " + QString::fromStdString(d.reason.english())));
            QVERIFY(d.reaction_time_s && d.endpoint_excursion_pct && d.maximum_excursion_pct &&
                    d.movement_velocity_deg_s && d.directional_control_pct);
            // The subject leaned to 80 % of each limit, starting 0.45 s after the cue.
            QVERIFY2(std::abs(*d.maximum_excursion_pct - 100 * reach) < 8.0,
                     qPrintable(id + QString(" max %1").arg(*d.maximum_excursion_pct)));
            QVERIFY2(std::abs(*d.endpoint_excursion_pct - 100 * reach) < 12.0,
                     qPrintable(id + QString(" end %1").arg(*d.endpoint_excursion_pct)));
            QVERIFY2(*d.reaction_time_s > rt - 0.05 && *d.reaction_time_s < rt + 0.45,
                     qPrintable(id + QString(" rt %1").arg(*d.reaction_time_s)));
            // Minimum-jerk over 1 s: 5–95 % of the distance in 0.6 s → 1.5 × amplitude per second.
            const double expected = 1.5 * reach * d.target.limit_deg;
            QVERIFY2(std::abs(*d.movement_velocity_deg_s - expected) < 0.35 * expected,
                     qPrintable(
                         id + QString(" vel %1 expected %2").arg(*d.movement_velocity_deg_s).arg(expected)));
            QVERIFY2(*d.directional_control_pct > 70.0,
                     qPrintable(id + QString(" dcl %1").arg(*d.directional_control_pct)));
        }
    }
    void quietStanceHasNoMovement() {
        SimulationParams p;
        p.duration_s = 30;
        p.imu = false;
        const Recording rec = simulate(p);
        AnalysisOptions opt;
        opt.all_com_methods = false;
        const TrialResult r = analyze(rec, opt);
        Series ap, ml;
        comAngles(r.com.front().ap, r.com.front().ml, r.pendulum->d_m, ap, ml);
        LosOptions lo;
        lo.onset_speed_deg_s = 2.0;
        const auto res = losMeasures(ap, ml, r.fs, losTargets(LosLimits{}, 100), {2, 10, 18}, lo);
        QCOMPARE(res.size(), std::size_t{8});
        QVERIFY(!res[0].reaction_time_s);
        QVERIFY(!res[0].reason.english().empty());
        QCOMPARE(QString::fromStdString(res[5].reason.english()), QString("no cue for this direction"));
        // Bad input: empty series never crash.
        const auto empty = losMeasures({}, {}, 100, losTargets(LosLimits{}, 100), {1.0}, lo);
        QVERIFY(!empty[0].reason.english().empty());
    }
};

QTEST_APPLESS_MAIN(TestLos)
#include "tst_los.moc"
