// Limits of stability: target geometry and the per-direction measures on a simulated directed-lean
// test whose leans (reach, reaction time, minimum-jerk movement) are known.
#include <QtTest>
#include <cmath>
#include <numbers>

#include "swaylab/core/analysis.h"
#include "swaylab/core/los.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;
using std::numbers::pi;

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
            // Through the body's dynamics and the analysis: onset ~0.07 s after the lean starts (the
            // 1 °/s threshold; noiseFreeLeansGiveTheirMeasuresExactly has the formulas exactly).
            QVERIFY2(*d.reaction_time_s > rt + 0.03 && *d.reaction_time_s < rt + 0.15,
                     qPrintable(id + QString(" rt %1").arg(*d.reaction_time_s)));
            // Minimum-jerk over 1 s: 5–95 % of the distance in 0.6 s → 1.5 × amplitude per second.
            const double expected = 1.5 * reach * d.target.limit_deg;
            QVERIFY2(std::abs(*d.movement_velocity_deg_s - expected) < 0.15 * expected,
                     qPrintable(
                         id + QString(" vel %1 expected %2").arg(*d.movement_velocity_deg_s).arg(expected)));
            QVERIFY2(*d.directional_control_pct > 90.0,
                     qPrintable(id + QString(" dcl %1").arg(*d.directional_control_pct)));
        }
    }
    // Noise-free leans whose every measure has a closed form: at rest until the cue + 0.45 s, a
    // minimum-jerk movement x(s) = 10s³ − 15s⁴ + 6s⁵ (s = t/D, D = 1 s) to 80 % of the limit, held
    // past the 8-s window, back between cues. One direction leans 10° off its axis. Each measure is
    // checked within what sampling at 100 Hz allows (NeuroCom definitions: onset at 1 °/s held 0.1 s,
    // endpoint where the speed falls to 10 % of its peak, velocity between 5 % and 95 % of the way,
    // directional control (on-axis − off-axis)/on-axis path).
    void noiseFreeLeansGiveTheirMeasuresExactly() {
        const double fs = 100, rt = 0.45, D = 1.0, reach = 0.8, offAxis = 10 * pi / 180;
        const auto targets = losTargets(LosLimits{}, 100.0);
        const auto x = [](double s) {
            return s <= 0 ? 0.0 : s >= 1 ? 1.0 : s * s * s * (10 - 15 * s + 6 * s * s);
        };
        const auto v = [](double s) {
            return s <= 0 || s >= 1 ? 0.0 : 30 * s * s * (1 - s) * (1 - s);
        };  // dx/ds
        std::vector<double> cues;
        const std::size_t n = static_cast<std::size_t>((2 + 8 * 10) * fs);
        Series ap(n, 0.0), ml(n, 0.0);
        for (int d = 0; d < 8; ++d) {
            const double cue = 2.0 + 10.0 * d;
            cues.push_back(cue);
            const double phi = d == 2 ? offAxis : 0.0;  // "right" leans 10° forward of its axis
            const double ua = targets[d].dir_ap, um = targets[d].dir_ml;
            const double dirAp = ua * std::cos(phi) + um * std::sin(phi),
                         dirMl = -ua * std::sin(phi) + um * std::cos(phi);
            const double P = reach * targets[d].limit_deg / std::cos(phi);  // its on-axis part is 80 %
            for (std::size_t i = 0; i < n; ++i) {
                const double t = static_cast<double>(i) / fs;
                if (t < cue || t >= cue + 10) continue;
                const double out = x((t - cue - rt) / D), back = x((t - cue - 8.5) / D);
                ap[i] += P * dirAp * (out - back), ml[i] += P * dirMl * (out - back);
            }
        }
        LosOptions lo;
        const auto res = losMeasures(ap, ml, fs, targets, cues, lo);
        // Closed forms, solved here by bisection on the polynomial.
        auto solve = [](auto f, double lo, double hi) {
            for (int k = 0; k < 200; ++k) {
                const double mid = (lo + hi) / 2;
                (f(lo) < 0) == (f(mid) < 0) ? lo = mid : hi = mid;
            }
            return (lo + hi) / 2;
        };
        for (int d = 0; d < 8; ++d) {
            const auto& r = res[static_cast<std::size_t>(d)];
            const QString id = QString::fromStdString(r.target.id);
            const double phi = d == 2 ? offAxis : 0.0,
                         A = reach * targets[d].limit_deg / std::cos(phi);  // along the path
            const double sOn = solve([&](double s) { return v(s) * A / D - lo.onset_speed_deg_s; }, 0, 0.5);
            const double sEnd = solve([&](double s) { return v(s) - 0.1 * v(0.5); }, 0.5, 1);
            const double x0 = x(sOn), xe = x(sEnd);
            const double sA = solve([&](double s) { return x(s) - (x0 + 0.05 * (xe - x0)); }, 0, 1);
            const double sB = solve([&](double s) { return x(s) - (x0 + 0.95 * (xe - x0)); }, 0, 1);
            const double onAxis = std::cos(phi);
            QVERIFY2(
                r.reaction_time_s && std::abs(*r.reaction_time_s - (rt + sOn * D)) <= 2 / fs,
                qPrintable(
                    id +
                    QString(" rt %1, closed form %2").arg(r.reaction_time_s.value_or(-1)).arg(rt + sOn * D)));
            QVERIFY2(std::abs(*r.maximum_excursion_pct - 100 * reach) < 0.05,
                     qPrintable(id + QString(" max %1").arg(*r.maximum_excursion_pct)));
            QVERIFY2(
                std::abs(*r.endpoint_excursion_pct - 100 * A * onAxis * xe / targets[d].limit_deg) < 0.3,
                qPrintable(
                    id +
                    QString(" end %1, closed form %2").arg(*r.endpoint_excursion_pct).arg(100 * reach * xe)));
            const double vel = 0.9 * (xe - x0) * A * onAxis / ((sB - sA) * D);
            QVERIFY2(
                r.movement_velocity_deg_s && std::abs(*r.movement_velocity_deg_s / vel - 1) < 0.02,
                qPrintable(
                    id +
                    QString(" vel %1, closed form %2").arg(r.movement_velocity_deg_s.value_or(-1)).arg(vel)));
            const double dcl = 100 * (1 - std::tan(phi));
            QVERIFY2(
                r.directional_control_pct && std::abs(*r.directional_control_pct - dcl) < 0.2,
                qPrintable(
                    id +
                    QString(" dcl %1, closed form %2").arg(r.directional_control_pct.value_or(-1)).arg(dcl)));
        }
        // The measure set: velocity in rad/s, the rest as computed.
        MeasureSet m;
        losMeasureSet(res, m);
        QVERIFY(std::abs(*m.value("los.forward.movement_velocity") -
                         *res[0].movement_velocity_deg_s * pi / 180) < 1e-12);
        QCOMPARE(*m.value("los.right.directional_control"), *res[2].directional_control_pct);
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
