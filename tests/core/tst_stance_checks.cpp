// The guided trial's stance checks (core/stance_checks): each fires on the exact sample its rule
// names, and not before.
#include <QtTest>

#include "swaylab/core/stance_checks.h"

using namespace swaylab;

class TestStanceChecks : public QObject {
    Q_OBJECT
  private slots:
    void steadyWeightNeedsTheWholeWindowWithinTolerance() {
        SteadyWeightDetector d(700.0, 0.1, 50.0, 5);
        // 4 good samples, one outside ±10 % (771 N), then 5 good: fires on the 5th of those.
        const double loads[] = {700, 690, 710, 705, 771, 700, 701, 702, 703, 704, 705};
        int firedAt = -1;
        double mean = 0;
        for (int i = 0; i < 11 && firedAt < 0; ++i)
            if (const auto m = d.feed(loads[i])) firedAt = i, mean = *m;
        QCOMPARE(firedAt, 9);
        QCOMPARE(mean, (700.0 + 701 + 702 + 703 + 704) / 5);
        // 630 N and 770 N are the edges of ±10 % of 700 N: inside.
        SteadyWeightDetector edge(700.0, 0.1, 50.0, 2);
        QVERIFY(!edge.feed(630.0));
        QVERIFY(edge.feed(770.0));
        // Unknown weight: any load of at least the minimum counts.
        SteadyWeightDetector unknown(0.0, 0.1, 50.0, 3);
        QVERIFY(!unknown.feed(60) && !unknown.feed(49.9) && !unknown.feed(60) && !unknown.feed(60));
        QCOMPARE(*unknown.feed(90), (60.0 + 60 + 90) / 3);
    }
    void stepOffAfterMinRunBelowTheFraction() {
        StepOffDetector d(700.0, 0.2, 3);  // below 140 N for 3 samples
        const double loads[] = {700, 139, 139, 600, 139, 100, 0, 0};
        int firedAt = -1;
        std::size_t run = 0;
        for (int i = 0; i < 8 && firedAt < 0; ++i)
            if (const auto r = d.feed(loads[i])) firedAt = i, run = *r;
        QCOMPARE(firedAt, 6);
        QCOMPARE(run, std::size_t{3});  // began at sample 6 + 1 − 3 = 4
        StepOffDetector exact(700.0, 0.2, 1);
        QVERIFY(!exact.feed(140.0));  // at the threshold: still on the plate
        QVERIFY(exact.feed(139.99));
    }
    void footLiftNamesTheSide() {
        FootLiftDetector d(0.1, 2);  // a side under 10 % of the load for 2 samples
        QVERIFY(!d.feed(700, 350, 350));
        QVERIFY(!d.feed(700, 60, 640));  // left up, 1 sample
        const auto lift = d.feed(700, 69, 631);
        QVERIFY(lift);
        QVERIFY(lift->side == FootLiftDetector::Side::Left);
        QCOMPARE(lift->run, std::size_t{2});
        FootLiftDetector r(0.1, 1);
        QVERIFY(!r.feed(700, 70, 630));  // exactly 10 %: not lifted
        QVERIFY(r.feed(700, 640, 60)->side == FootLiftDetector::Side::Right);
        QVERIFY(!r.feed(0, 0, 0));  // nobody on the plate: not a foot lift
    }
};

QTEST_APPLESS_MAIN(TestStanceChecks)
#include "tst_stance_checks.moc"
