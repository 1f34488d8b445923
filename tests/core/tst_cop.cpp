// The COP module (science.md §2) on its own: known loads in, known COP and free moment out.
#include <QtTest>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "swaylab/core/cop.h"

using namespace swaylab;

namespace {
// Loads on a six-component plate: a force F applied at (ap, ml) on the surface (relative to its
// centre) and a free moment tz about the vertical, as the transducer reports them: the moment
// about its origin, M = M' − F × r with M' = P × F + (0, 0, tz) and r = surface − origin.
struct Load {
    double fx, fy, fz, ap, ml, tz;
};
void put(SixAxis& s, const PlateGeometry& g, const Load& l) {
    const double rx = g.surface_from_origin_ap, ry = g.surface_from_origin_ml,
                 rz = g.surface_from_origin_down;
    const double mxs = l.ml * l.fz, mys = -l.ap * l.fz, mzs = l.ap * l.fy - l.ml * l.fx + l.tz;
    s.fx.push_back(l.fx);
    s.fy.push_back(l.fy);
    s.fz.push_back(l.fz);
    s.mx.push_back(mxs - (l.fy * rz - l.fz * ry));
    s.my.push_back(mys - (l.fz * rx - l.fx * rz));
    s.mz.push_back(mzs - (l.fx * ry - l.fy * rx));
}
PlateGeometry offsetPlate() {
    PlateGeometry g;
    g.surface_from_origin_ap = 0.0021;  // a transducer origin off-centre and 41 mm below the surface
    g.surface_from_origin_ml = -0.0013;
    g.surface_from_origin_down = -0.041;
    g.centre_ap = 0.05;
    g.centre_ml = -0.11;
    return g;
}
}  // namespace

class TestCop : public QObject {
    Q_OBJECT
  private slots:
    // The applied point and free moment come back, shifted by the plate centre; every length up to
    // 9 (the two-sample loop's tail) and a 60-s trial.
    void sixAxisRecoversThePointOfApplication() {
        std::mt19937 g(1);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const PlateGeometry geo = offsetPlate();
        for (std::size_t n : {1, 2, 3, 4, 5, 8, 9, 6000}) {
            SixAxis s;
            std::vector<Load> loads;
            for (std::size_t i = 0; i < n; ++i) {
                const Load l{5 * u(g), 5 * u(g), 600 + 50 * u(g), 0.1 * u(g), 0.08 * u(g), 0.3 * u(g)};
                loads.push_back(l);
                put(s, geo, l);
            }
            const CopSeries c = copFromSixAxis(s, geo, 20.0);
            QCOMPARE(c.ap.size(), n);
            QCOMPARE(c.invalidCount(), std::size_t{0});
            for (std::size_t i = 0; i < n; ++i) {
                QVERIFY(std::abs(c.ap[i] - (loads[i].ap + geo.centre_ap)) < 1e-12);
                QVERIFY(std::abs(c.ml[i] - (loads[i].ml + geo.centre_ml)) < 1e-12);
                QVERIFY(std::abs(c.tz[i] - loads[i].tz) < 1e-9);
                QCOMPARE(c.fz[i], loads[i].fz);
            }
        }
    }
    // Low |Fz| (stepping off), zero, NaN and ±∞ in any channel are masked: valid 0, the COP holding
    // the previous valid value (the next one at the start), the free moment 0.
    void sixAxisMasksLowLoadAndNonFinite() {
        const PlateGeometry geo = offsetPlate();
        SixAxis s;
        const std::vector<Load> loads = {{0, 0, 5, 0.02, 0.01, 0},     {1, 0, 600, 0.03, 0.02, 0.1},
                                         {0, 0, 0, 0, 0, 0},           {0, 1, 610, 0.04, -0.01, 0.2},
                                         {0, 0, 620, 0.05, 0.00, 0.0}, {0, 0, -3, 0.01, 0.01, 0},
                                         {2, 2, 630, -0.02, 0.03, 0.3}};
        for (const auto& l : loads) put(s, geo, l);
        s.mx[4] = std::nan("");
        s.fy[6] = INFINITY;
        const CopSeries c = copFromSixAxis(s, geo, 20.0);
        const std::vector<std::uint8_t> expected = {0, 1, 0, 1, 0, 0, 0};
        QCOMPARE(c.valid, expected);
        QVERIFY(std::abs(c.ap[0] - (0.03 + geo.centre_ap)) < 1e-12);  // the next valid one
        QCOMPARE(c.ap[2], c.ap[1]);
        for (std::size_t i : {4, 5, 6}) {
            QCOMPARE(c.ap[i], c.ap[3]);
            QCOMPARE(c.ml[i], c.ml[3]);
            QCOMPARE(c.tz[i], 0.0);
        }
    }
    // The vector loop computes exactly the per-sample formulas of cop.h (same operations, same
    // order): bit-identical COP and free moment, masked samples included.
    void sixAxisIsBitIdenticalToThePerSampleFormula() {
        std::mt19937 g(2);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const PlateGeometry geo = offsetPlate();
        const double rx = geo.surface_from_origin_ap, ry = geo.surface_from_origin_ml,
                     rz = geo.surface_from_origin_down;
        for (std::size_t n = 1; n <= 33; ++n)
            for (int rep = 0; rep < 8; ++rep) {
                SixAxis s;
                const double sign = rep % 4 == 3 ? -1.0 : 1.0;  // reaction forces (PDS) are negative
                for (std::size_t i = 0; i < n; ++i)
                    put(s, geo,
                        {5 * u(g), 5 * u(g), sign * (300 + 300 * u(g)), 0.1 * u(g), 0.08 * u(g), 0.3 * u(g)});
                if (rep % 2) s.mz[g() % n] = rep % 4 == 1 ? std::nan("") : -INFINITY;
                if (rep % 3 == 0) s.fz[g() % n] = 0.0;
                const CopSeries c = copFromSixAxis(s, geo, 20.0);
                for (std::size_t i = 0; i < n; ++i) {
                    const double fx = s.fx[i], fy = s.fy[i], fz = s.fz[i];
                    const double mx = s.mx[i] + (fy * rz - fz * ry);
                    const double my = s.my[i] + (fz * rx - fx * rz);
                    const double mz = s.mz[i] + (fx * ry - fy * rx);
                    const bool ok = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(fz) &&
                                    std::isfinite(mx) && std::isfinite(my) && std::isfinite(mz) &&
                                    !(std::abs(fz) < 20.0) && fz != 0.0;
                    QCOMPARE(c.valid[i] != 0, ok);
                    if (!ok) continue;
                    const double ap = -my / fz, ml = mx / fz;
                    QCOMPARE(std::bit_cast<std::uint64_t>(c.ap[i]),
                             std::bit_cast<std::uint64_t>(ap + geo.centre_ap));
                    QCOMPARE(std::bit_cast<std::uint64_t>(c.ml[i]),
                             std::bit_cast<std::uint64_t>(ml + geo.centre_ml));
                    QCOMPARE(std::bit_cast<std::uint64_t>(c.tz[i]),
                             std::bit_cast<std::uint64_t>(mz - (ap * fy - ml * fx)));
                }
            }
    }
    // Wii-Balance-Board geometry: a load on one corner puts the COP on that corner; equal loads
    // put it in the middle; the left/right distribution is the left cells' share.
    void loadCellsCornersAndDistribution() {
        LoadCells lc;
        auto row = [&](double tl, double tr, double bl, double br) {
            lc.tl.push_back(tl), lc.tr.push_back(tr), lc.bl.push_back(bl), lc.br.push_back(br);
        };
        row(400, 0, 0, 0);        // front-left corner
        row(0, 0, 0, 400);        // back-right corner
        row(100, 100, 100, 100);  // centre
        row(150, 50, 150, 50);    // 75 % on the left
        row(1, 1, 1, 1);          // 4 N: off the board
        const CopSeries c = copFromLoadCells(lc, 20.0);
        const double w = lc.width_ml / 2, l = lc.length_ap / 2;
        QVERIFY(std::abs(c.ap[0] - l) < 1e-15 && std::abs(c.ml[0] + w) < 1e-15);
        QVERIFY(std::abs(c.ap[1] + l) < 1e-15 && std::abs(c.ml[1] - w) < 1e-15);
        QVERIFY(std::abs(c.ap[2]) < 1e-15 && std::abs(c.ml[2]) < 1e-15);
        QVERIFY(std::abs(c.ml[3] + w / 2) < 1e-15);
        QCOMPARE(c.valid, (std::vector<std::uint8_t>{1, 1, 1, 1, 0}));
        QCOMPARE(c.fz[2], 400.0);
        const LoadDistribution d = loadDistribution(lc);
        QCOMPARE(d.left[3], 300.0);
        QCOMPARE(d.right[3], 100.0);
        QVERIFY(d.mean_left_fraction > 0.5 && d.mean_left_fraction < 1.0);
    }
    // Two plates, one under each foot: the load-weighted mean of their COPs, valid where the sum
    // carries the subject even when one foot is lifted.
    void netCopOfTwoPlates() {
        CopSeries left, right;
        left.ap = {0.01, 0.02, 0.0};
        left.ml = {-0.1, -0.1, -0.1};
        left.fz = {300, 450, 0};
        left.valid = {1, 1, 0};
        right.ap = {0.03, 0.00, 0.05};
        right.ml = {0.1, 0.1, 0.1};
        right.fz = {300, 150, 600};
        right.valid = {1, 1, 1};
        const CopSeries net = netCop({left, right}, 20.0);
        QVERIFY(std::abs(net.ap[0] - 0.02) < 1e-15 && std::abs(net.ml[0]) < 1e-15);
        QVERIFY(std::abs(net.ap[1] - 0.015) < 1e-15 && std::abs(net.ml[1] + 0.05) < 1e-15);
        QVERIFY(std::abs(net.ap[2] - 0.05) < 1e-15 && std::abs(net.ml[2] - 0.1) < 1e-15);  // one foot
        QCOMPARE(net.fz[1], 600.0);
        QCOMPARE(net.invalidCount(), std::size_t{0});
    }
};

QTEST_APPLESS_MAIN(TestCop)
#include "tst_cop.moc"
