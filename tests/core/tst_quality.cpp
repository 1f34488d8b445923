// Bad input never crashes or hangs; it gives a clear null with a reason and a quality flag.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>

#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;

namespace {
Recording copOnly(std::size_t n, double fs, double value) {
    Recording r;
    r.fs = fs;
    r.cop_ap.assign(n, value);
    r.cop_ml.assign(n, value);
    return r;
}
std::size_t nulls(const TrialResult& r) {
    std::size_t k = 0;
    for (const auto& [id, m] : r.measures.items())
        if (!m.value) {
            if (m.reason.english().empty()) qFatal("null without a reason: %s", id.c_str());
            ++k;
        }
    return k;
}
}  // namespace

class TestQuality : public QObject {
    Q_OBJECT
  private slots:
    void emptyRecording() {
        const TrialResult r = analyze(Recording{}, AnalysisOptions{});
        QVERIFY(r.quality.has("too_short"));
        QVERIFY(nulls(r) > 90);
        QVERIFY(!r.measures.value("cop.mean_velocity"));
    }
    void constantSignal() {
        const TrialResult r = analyze(copOnly(3000, 100, 0.01), AnalysisOptions{});
        QCOMPARE(*r.measures.value("cop.path_length"), 0.0);
        const Measure* mf = r.measures.find("cop.mean_frequency");
        QVERIFY(mf && !mf->value && !mf->reason.english().empty());
        QVERIFY(!r.measures.value("cop.mean_power_frequency.ap"));
    }
    void veryShort() {
        const TrialResult r = analyze(copOnly(50, 100, 0.003), AnalysisOptions{});
        const Measure* m = r.measures.find("cop.ellipse_area_95");
        QVERIFY(m && !m->value);
        QVERIFY(QString::fromStdString(m->reason.english()).contains("too short"));
        // The reason gives the durations as a person writes them: "0.5 s < 2 s".
        QVERIFY2(QString::fromStdString(m->reason.english()).endsWith(": 0.5 s < 2 s"),
                 m->reason.english().c_str());
        const Measure* spec = r.measures.find("cop.mean_power_frequency.ap");
        QVERIFY2(spec && spec->reason.english().find(": 0.5 s < 10 s") != std::string::npos,
                 spec->reason.english().c_str());
    }
    void nanLadenAndDropouts() {
        SimulationParams p;
        p.duration_s = 30;
        p.imu = false;
        Recording rec = simulate(p);
        for (std::size_t i = 1000; i < 1003; ++i) rec.plates[0].fz[i] = std::nan("");
        for (auto* s : {&rec.plates[0].fx, &rec.plates[0].fy, &rec.plates[0].fz, &rec.plates[0].mx,
                        &rec.plates[0].my, &rec.plates[0].mz})
            (*s)[2000] = 0.0;
        const TrialResult r = analyze(rec, AnalysisOptions{});
        QVERIFY(r.quality.has("non_finite"));
        QVERIFY(r.quality.has("dropout"));
        QVERIFY(r.quality.has("gap_interpolated"));
        QVERIFY(r.measures.value("cop.ellipse_area_95"));  // short gaps are bridged, the trial is usable
        QVERIFY(std::isfinite(*r.measures.value("cop.mean_velocity")));
    }
    void allNan() {
        Recording r = copOnly(1000, 100, std::nan(""));
        const TrialResult res = analyze(r, AnalysisOptions{});
        QVERIFY(res.quality.has("too_short"));
        QVERIFY(!res.measures.value("cop.rms"));
    }
    // A low-pass the trial's rate cannot carry (prieto1996's 5 Hz on a 10-Hz recording): null
    // measures with the reason and an error flag, not an exception (found by fuzz_analysis).
    void lowpassAboveTheRateIsNullNotAThrow() {
        Recording r = copOnly(600, 10, 0.0);
        for (std::size_t i = 0; i < r.cop_ap.size(); ++i)
            r.cop_ap[i] = 0.01 * std::sin(0.3 * static_cast<double>(i)),
            r.cop_ml[i] = 0.005 * std::cos(0.2 * static_cast<double>(i));
        AnalysisOptions o;
        o.conventions = Conventions::preset_prieto1996();
        QVERIFY(o.conventions.lowpass_hz > 0.45 * 10);
        TrialResult res;
        try {
            res = analyze(r, o);
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        QVERIFY(res.quality.has("lowpass_above_rate"));
        QCOMPARE(res.quality.find("lowpass_above_rate")->severity, Severity::Error);
        const Measure* m = res.measures.find("cop.mean_velocity");
        QVERIFY(m && !m->value);
        QVERIFY2(QString::fromStdString(m->reason.english()).contains("must be below 0.45·fs = 4.5 Hz"),
                 m->reason.english().c_str());
        QVERIFY(nulls(res) > 20);
    }
    void stepOffIsFlaggedAndExcluded() {
        SimulationParams p;
        p.duration_s = 40;
        p.step_off_at_s = 30;
        p.imu = false;
        const TrialResult r = analyze(simulate(p), AnalysisOptions{});
        QVERIFY(r.quality.has("low_fz"));
        // Where it starts: the step off at 30 s (the load falls below 5 % of body weight within
        // a few tenths of a second).
        const double t = r.quality.find("low_fz")->first_time;
        QVERIFY2(t >= 30.0 && t < 31.0, qPrintable(QString::number(t)));
        QVERIFY(r.quality.has("segment_analysed"));
        QVERIFY(r.cop.ap.size() <= 3000);
        QVERIFY(r.measures.value("cop.ellipse_area_95"));
    }
    // Each flag says where its samples are, so that the review shades those and nothing else: a
    // stretch per run of consecutive samples, sample i at i/fs on the recording's time axis.
    void flagsSayWhereTheirSamplesAre() {
        SimulationParams p;
        p.duration_s = 40;
        p.imu = false;
        Recording rec = simulate(p);
        const double fs = rec.fs;
        QCOMPARE(fs, 100.0);
        for (std::size_t i = 1000; i < 1003; ++i) rec.plates[0].fz[i] = std::nan("");
        for (std::size_t i : {2000, 2500})
            for (auto* s : {&rec.plates[0].fx, &rec.plates[0].fy, &rec.plates[0].fz, &rec.plates[0].mx,
                            &rec.plates[0].my, &rec.plates[0].mz})
                (*s)[i] = 0.0;
        for (std::size_t i = 3000; i < 3100; ++i) rec.plates[0].fz[i] = 3.0;  // off the plate, 1 s
        const TrialResult r = analyze(rec, AnalysisOptions{});
        auto spans = [&](const char* id) {
            const QualityFlag* f = r.quality.find(id);
            if (!f) qFatal("no %s flag", id);
            QString out;
            for (const TimeSpan& sp : f->spans) out += QString("[%1, %2) ").arg(sp.start_s).arg(sp.end_s);
            return out.trimmed();
        };
        QCOMPARE(spans("non_finite"), QString("[10, 10.03)"));
        QCOMPARE(spans("dropout"), QString("[20, 20.01) [25, 25.01)"));
        QCOMPARE(spans("low_fz"), QString("[30, 31)"));
        // The longest valid stretch is 0–30 s (the short gaps bridged): left out, 30–40 s.
        QCOMPARE(r.start_time, 0.0);
        QCOMPARE(spans("segment_analysed"), QString("[30, 40)"));
        QCOMPARE(r.quality.find("segment_analysed")->count, std::size_t{1000});
        // The COM's unreliable edges, at both ends of the analysed part; as many samples as counted.
        const QualityFlag* e = r.quality.find("com_edges");
        QVERIFY(e);
        QCOMPARE(e->spans.size(), std::size_t{2});
        QCOMPARE(e->spans[0].start_s, 0.0);
        QCOMPARE(e->spans[1].end_s, 30.0);
        double covered = 0;
        for (const TimeSpan& sp : e->spans) covered += sp.end_s - sp.start_s;
        QVERIFY(std::abs(covered * fs - static_cast<double>(e->count)) < 1e-6);
        // A trial analysed from 11 s: its COM edges from 11 s on (the recording's time, as plotted).
        Recording late = simulate(p);
        for (std::size_t i = 1000; i < 1100; ++i) late.plates[0].fz[i] = 3.0;
        const TrialResult rl = analyze(late, AnalysisOptions{});
        QCOMPARE(rl.start_time, 11.0);
        QCOMPARE(rl.quality.find("com_edges")->spans.front().start_s, 11.0);
        QCOMPARE(rl.quality.find("com_edges")->spans.back().end_s, 40.0);
        QCOMPARE(rl.quality.find("segment_analysed")->spans.size(), std::size_t{1});
        QCOMPARE(rl.quality.find("segment_analysed")->spans.front().end_s, 11.0);
        // Flags about the whole trial have none.
        QVERIFY(r.quality.find("force_offset") == nullptr || r.quality.find("force_offset")->spans.empty());
        // At most kMaxFlagSpans stretches, the first ones; the count counts every sample.
        Recording many = simulate(p);
        for (std::size_t i = 10; i < 4000; i += 10) many.plates[0].mx[i] = std::nan("");
        const TrialResult rm = analyze(many, AnalysisOptions{});
        QCOMPARE(rm.quality.find("non_finite")->count, std::size_t{399});
        QCOMPARE(rm.quality.find("non_finite")->spans.size(), kMaxFlagSpans);
        QCOMPARE(rm.quality.find("non_finite")->spans.back().start_s, 2560 / fs);
    }
    // An IMU that does not cover the plate's analysed part, or whose channels differ in length, on a
    // trial analysed from 5 s: the IMU is refused with its reason, the plate's measures stand.
    void imuOutsideOrUnequalOnATrimmedTrial() {
        SimulationParams p;
        p.duration_s = 30;
        const Recording rec = simulate(p);
        AnalysisOptions o;
        o.conventions.trim_s = 5;
        Recording shortImu = rec, unequal = rec;
        for (Series* ch : {&shortImu.imu->acc_ap, &shortImu.imu->acc_ml, &shortImu.imu->acc_v,
                           &shortImu.imu->gyro_ap, &shortImu.imu->gyro_ml, &shortImu.imu->gyro_v})
            ch->resize(300);  // 3 s: ends before the analysed part starts
        shortImu.imu->time.clear();
        unequal.imu->gyro_ml.resize(unequal.imu->gyro_ml.size() / 3);
        for (const Recording* r : {&shortImu, &unequal}) {
            const TrialResult res = analyze(*r, o);
            QCOMPARE(res.start_time, 5.0);
            QVERIFY(res.quality.has("imu_invalid"));
            QVERIFY(!res.measures.value("imu.acc_rms.ap"));
            QVERIFY(res.measures.value("cop.mean_velocity"));
        }
    }
    // A constant reading while the subject is off the plate (an unloaded sensor of a quantised
    // device; here Fz held at 3 N for a second) is not amplifier saturation; a channel pinned at its
    // extreme while the subject stands on the plate still is.
    void offPlateConstantIsNotSaturation() {
        SimulationParams p;
        p.duration_s = 30;
        p.imu = false;
        Recording rec = simulate(p);
        for (std::size_t i = 1000; i < 1100; ++i) rec.plates[0].fz[i] = 3.0;
        const TrialResult off = analyze(rec, AnalysisOptions{});
        QVERIFY(off.quality.has("low_fz"));
        QVERIFY2(!off.quality.has("saturation"),
                 off.quality.has("saturation") ? off.quality.find("saturation")->message().c_str() : "");
        auto& my = rec.plates[0].my;
        const double top = *std::max_element(my.begin(), my.end()) + 1.0;
        for (std::size_t i = 1500; i < 1520; ++i) my[i] = top;
        const TrialResult pinned = analyze(rec, AnalysisOptions{});
        const QualityFlag* f = pinned.quality.find("saturation");
        QVERIFY(f);
        QCOMPARE(f->count, std::size_t{20});
        QCOMPARE(f->spans.size(), std::size_t{1});
        QCOMPARE(f->spans[0].start_s, 15.0);
        QCOMPARE(f->spans[0].end_s, 15.2);
    }
    // A plate whose samples come at irregular event times (the Wii Balance Board: ~80 events a
    // second at a nominal 100 Hz, ±3 ms jitter) is analysed on a uniform grid made on its stamps:
    // its measures match those of the same sway sampled uniformly (within 2 %; 0.16 % seen), and a
    // 0.3-s pause is left missing, not made up. Taken as uniform at the nominal rate (as before),
    // the trial lasted 20 % less and its velocity came out 25 % too high.
    void irregularStampsAreResampledOnTheStamps() {
        SimulationParams p;
        p.duration_s = 60;
        p.fp_rate_hz = 1000;
        p.imu = false;
        // The sway alone: white measurement noise would be averaged by any interpolation (less
        // path) and is not what the comparison is about.
        p.force_noise_n = p.fz_noise_n = p.moment_noise_nm = 0;
        const Recording fine = simulate(p);
        auto at = [&](const Series& s, double t) {
            const double x = t * 1000;
            const auto i = std::min(static_cast<std::size_t>(x), s.size() - 2);
            return s[i] + (x - static_cast<double>(i)) * (s[i + 1] - s[i]);
        };
        auto sampled = [&](const Series& times, double fs) {
            Recording r;
            r.fs = fs;
            r.geometry = fine.geometry;
            r.plates.resize(1);
            r.time = times;
            const auto& f = fine.plates[0];
            auto& o = r.plates[0];
            for (double t : times) {
                o.fx.push_back(at(f.fx, t)), o.fy.push_back(at(f.fy, t)), o.fz.push_back(at(f.fz, t));
                o.mx.push_back(at(f.mx, t)), o.my.push_back(at(f.my, t)), o.mz.push_back(at(f.mz, t));
            }
            return r;
        };
        Series uniformT, eventT;
        // The reference: the same sway sampled uniformly at the events' mean rate (80 Hz), so that
        // the noise a rate adds to the path is the same.
        for (std::size_t k = 0; k < 4800; ++k) uniformT.push_back(0.005 + static_cast<double>(k) / 80);
        std::mt19937 g(3);
        std::uniform_real_distribution<double> jitter(-0.003, 0.003);
        Series pausedT;  // the same with a 0.3-s pause
        for (double t = 0.005; t < 59.9;) {
            eventT.push_back(t);
            t += 0.0125 + jitter(g);
        }
        for (double t : eventT)
            if (t < 30 || t > 30.3) pausedT.push_back(t);
        const TrialResult ref = analyze(sampled(uniformT, 80), AnalysisOptions{});
        const Recording events = sampled(eventT, 100);
        const TrialResult got = analyze(events, AnalysisOptions{});
        QVERIFY(got.quality.has("time_nonuniform"));
        QVERIFY(got.quality.has("time_resampled"));
        QVERIFY2(
            got.quality.find("time_resampled")->message().find("resampled to 80 Hz") != std::string::npos,
            got.quality.find("time_resampled")->message().c_str());
        const auto u = uniformOnStamps(sampled(pausedT, 100));
        QVERIFY(u);
        std::size_t missing = 0;
        for (double v : u->plates[0].fz) missing += std::isnan(v);
        QVERIFY2(missing >= 22 && missing <= 26,
                 qPrintable(QString::number(missing)));  // the 0.3-s pause at 80 Hz
        for (const char* id : {"cop.mean_velocity", "cop.ellipse_area_95", "cop.rms"}) {
            const double a = *ref.measures.value(id), b = *got.measures.value(id);
            qInfo("%s: uniform %.6g, resampled events %.6g (%+.2f %%)", id, a, b, 100 * (b - a) / a);
            QVERIFY2(std::abs(b - a) < 0.02 * a, id);
        }
        Recording asUniform = events;  // the old reading: the events taken as 100 Hz samples
        asUniform.time.clear();
        const double old = *analyze(asUniform, AnalysisOptions{}).measures.value("cop.mean_velocity");
        QVERIFY(old > 1.15 * *ref.measures.value("cop.mean_velocity"));
    }
    void duplicateTimestampsAndSaturation() {
        Recording r = copOnly(3000, 100, 0.0);
        r.time.resize(3000);
        for (std::size_t i = 0; i < r.time.size(); ++i) {
            r.time[i] = static_cast<double>(i) / 100;
            r.cop_ap[i] = 0.001 * std::sin(static_cast<double>(i) * 0.01);
        }
        r.time[500] = r.time[499];
        for (std::size_t i = 1000; i < 1020; ++i) r.cop_ap[i] = 0.002;  // pinned at the maximum
        const TrialResult res = analyze(r, AnalysisOptions{});
        QVERIFY(res.quality.has("time_duplicate"));
        QVERIFY(res.quality.has("saturation"));
        // Where: the duplicated stamp's sample, the pinned run.
        QCOMPARE(res.quality.find("time_duplicate")->spans.size(), std::size_t{1});
        QCOMPARE(res.quality.find("time_duplicate")->spans[0].start_s, 5.0);
        QCOMPARE(res.quality.find("time_duplicate")->spans[0].end_s, 501 / 100.0);
        QCOMPARE(res.quality.find("saturation")->count, std::size_t{20});
        QCOMPARE(res.quality.find("saturation")->first_time, 10.0);
        QCOMPARE(res.quality.find("saturation")->spans.size(), std::size_t{1});
        QCOMPARE(res.quality.find("saturation")->spans[0].start_s, 10.0);
        QCOMPARE(res.quality.find("saturation")->spans[0].end_s, 10.2);
    }
    // The saturation count: samples in runs of >= minRun at the channel's finite minimum or maximum;
    // shorter runs, other values, NaN/∞ and constant channels count nothing.
    void saturationCountsRunsAtTheExtremes() {
        Series x(200);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.1 * static_cast<double>(i));
        QCOMPARE(countSaturated(x), std::size_t{0});
        for (std::size_t i = 20; i < 27; ++i) x[i] = 1.5;   // 7 at the maximum
        for (std::size_t i = 60; i < 64; ++i) x[i] = 1.5;   // 4: too short
        for (std::size_t i = 100; i < 105; ++i) x[i] = -2;  // 5 at the minimum
        x[150] = std::nan("");
        x[151] = INFINITY;
        x[152] = -INFINITY;
        QCOMPARE(countSaturated(x), std::size_t{12});
        QCOMPARE(countSaturated(x, 4), std::size_t{16});
        QCOMPARE(countSaturated(x, 8), std::size_t{0});
        QCOMPARE(countSaturated(Series(50, 3.0)), std::size_t{0});
        QCOMPARE(countSaturated(Series(3, 1.0), 5), std::size_t{0});
        // Every length from 1 to 70 (the vector loops' tails), extremes and non-finite values at
        // random places, against a plain count.
        auto reference = [](const Series& v, std::size_t minRun) {
            double lo = INFINITY, hi = -INFINITY;
            for (double a : v)
                if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, a);
            if (!(hi > lo)) return std::size_t{0};
            // The resolution: the smallest step; a run whose finite neighbours are all one step
            // from it, in runs of at least a tenth of its length, is a smooth top, not saturation.
            double q = INFINITY;
            for (std::size_t i = 1; i < v.size(); ++i)
                if (const double d = std::abs(v[i] - v[i - 1]); d > 0 && d < q) q = d;
            std::size_t total = 0;
            for (double e : {lo, hi})
                for (std::size_t i = 0; i < v.size();) {
                    std::size_t j = i;
                    while (j < v.size() && v[j] == e) ++j;
                    int near = 0, far = 0;
                    auto side = [&](std::size_t at, int dir) {
                        std::size_t run = 0;
                        for (std::size_t k = at; k < v.size() && v[k] == v[at];
                             k += static_cast<std::size_t>(dir))
                            ++run;
                        (std::abs(v[at] - e) <= 1.5 * q &&
                                 static_cast<double>(run) >= std::max(1.0, 0.1 * static_cast<double>(j - i))
                             ? near
                             : far)++;
                    };
                    if (i > 0 && std::isfinite(v[i - 1])) side(i - 1, -1);
                    if (j < v.size() && std::isfinite(v[j])) side(j, 1);
                    if (j - i >= minRun && !(near > 0 && far == 0)) total += j - i;
                    i = j > i ? j : i + 1;
                }
            return total;
        };
        // A clean sinusoid printed to 0.01 (a serial device's resolution) has flat tops of many
        // samples one step above their neighbours: no saturation. The same clipped at 90 % of its
        // amplitude reaches the clip in steps of many hundredths: saturation.
        Series s(2000), clipped(2000);
        for (std::size_t i = 0; i < s.size(); ++i) {
            s[i] = std::round(100 * 10 * std::sin(2 * M_PI * 0.3 * static_cast<double>(i) / 1000)) / 100;
            clipped[i] = std::min(s[i], 9.0);
        }
        QCOMPARE(countSaturated(s), std::size_t{0});
        QVERIFY(countSaturated(clipped) > 100);
        std::mt19937 g(7);
        for (std::size_t len = 1; len <= 70; ++len)
            for (int rep = 0; rep < 20; ++rep) {
                Series v(len);
                for (auto& a : v) a = static_cast<double>(g() % 5) - 2.0;  // many ties at ±2
                if (g() % 3 == 0) v[g() % len] = std::nan("");
                if (g() % 4 == 0) v[g() % len] = g() % 2 ? INFINITY : -INFINITY;
                for (std::size_t minRun : {1, 2, 3})
                    QCOMPARE(countSaturated(v, minRun), reference(v, minRun));
            }
    }
    void nonFiniteMaskMatchesPerValueTest() {
        // Every length from 1 to 40 (the vector loop's tail), three channels, NaN, −NaN, +∞ and −∞
        // at random places of one or two channels (or none), against std::isfinite per value.
        std::mt19937 g(5);
        const double bad[] = {std::nan(""), -std::nan(""), INFINITY, -INFINITY};
        for (std::size_t len = 1; len <= 40; ++len)
            for (int rep = 0; rep < 24; ++rep) {
                std::vector<Series> ch(3, Series(len));
                for (auto& c : ch)
                    for (auto& v : c) v = std::uniform_real_distribution<double>(-5.0, 5.0)(g);
                for (int k = 0; k < rep % 3; ++k) ch[g() % 3][g() % len] = bad[g() % 4];
                const auto m = findNonFinite({&ch[0], &ch[1], &ch[2]});
                QCOMPARE(m.size(), len);
                for (std::size_t i = 0; i < len; ++i) {
                    const bool expected =
                        !std::isfinite(ch[0][i]) || !std::isfinite(ch[1][i]) || !std::isfinite(ch[2][i]);
                    QCOMPARE(m[i] != 0, expected);
                }
            }
    }
    void hugeInputIsHandled() {
        // 2 hours at 100 Hz: analysed without trouble (no O(n²) step).
        const std::size_t n = 720000;
        Recording r;
        r.fs = 100;
        r.cop_ap.resize(n);
        r.cop_ml.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            r.cop_ap[i] = 0.003 * std::sin(i * 0.013) + 0.001 * std::sin(i * 0.21);
            r.cop_ml[i] = 0.002 * std::cos(i * 0.017);
        }
        AnalysisOptions o;
        o.all_com_methods = false;
        const TrialResult res = analyze(r, o);
        QVERIFY(res.measures.value("cop.range"));
    }
};

QTEST_APPLESS_MAIN(TestQuality)
#include "tst_quality.moc"
