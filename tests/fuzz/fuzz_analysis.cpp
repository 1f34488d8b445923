// The analysis core on recordings shaped by the fuzzer: the layout (COP only, one six-axis plate,
// four load cells, two plates; with or without an IMU and time stamps), the rate, the length and the
// subject come from the first bytes; a plausible sway trial is generated from a seed in the next
// ones; every further 6 bytes damage it: NaN, ±∞, zero rows, huge or tiny values, constant runs,
// steps, repeated time stamps, IMU channels cut short; the trim too. analyze() must neither crash nor throw,
// and every measure must be a finite number or null with its reason (never a silent NaN).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>

#include "swaylab/core/analysis.h"

using namespace swaylab;

namespace {
struct Bytes {
    const std::uint8_t* p;
    std::size_t n, at = 0;
    std::uint8_t u8() { return at < n ? p[at++] : 0; }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | u8() << 8); }
    std::uint32_t u32() {
        return static_cast<std::uint32_t>(u16() | static_cast<std::uint32_t>(u16()) << 16);
    }
    bool more() const { return at + 6 <= n; }
};

Series* channel(Recording& r, unsigned k) {
    std::vector<Series*> all = {&r.cop_ap, &r.cop_ml, &r.time};
    for (auto& p : r.plates)
        for (Series* s : {&p.fx, &p.fy, &p.fz, &p.mx, &p.my, &p.mz}) all.push_back(s);
    if (r.load_cells)
        for (Series* s : {&r.load_cells->tl, &r.load_cells->tr, &r.load_cells->bl, &r.load_cells->br})
            all.push_back(s);
    if (r.imu)
        for (Series* s : {&r.imu->acc_ap, &r.imu->acc_ml, &r.imu->acc_v, &r.imu->gyro_ap, &r.imu->gyro_ml})
            all.push_back(s);
    Series* s = all[k % all.size()];
    return s->empty() ? nullptr : s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes b{data, size};
    const std::uint8_t shape = b.u8();
    const double rates[] = {100, 1000, 50, 10, 1, 0, 200, 33.3};
    const std::uint8_t rate = b.u8();
    const double fs = rates[rate % 8];
    const double trims[] = {0, 0, 0, 0.5, 1, 2, 5, 20};  // [s] from the rate byte's upper bits
    const double trim = trims[(rate >> 3) % 8];
    const std::size_t n = b.u16() % 4001;
    std::mt19937 g(b.u32());
    std::normal_distribution<double> noise(0.0, 1.0);
    Recording r;
    r.fs = fs;
    const unsigned layout = shape & 3;
    Series ap(n), ml(n);
    double x = 0, y = 0;
    for (std::size_t i = 0; i < n; ++i) ap[i] = x += 2e-4 * noise(g), ml[i] = y += 1e-4 * noise(g);
    if (layout == 0) {
        r.cop_ap = ap, r.cop_ml = ml;
    } else if (layout == 1 || layout == 3) {
        const int plates = layout == 1 ? 1 : 2;
        for (int k = 0; k < plates; ++k) {
            SixAxis s;
            for (std::size_t i = 0; i < n; ++i) {
                const double fz = 600.0 / plates + 5 * noise(g), fx = noise(g), fy = noise(g);
                s.fx.push_back(fx), s.fy.push_back(fy), s.fz.push_back(fz);
                s.mx.push_back(ml[i] * fz), s.my.push_back(-ap[i] * fz), s.mz.push_back(0.1 * noise(g));
            }
            r.plates.push_back(std::move(s));
            PlateGeometry geo;
            geo.centre_ml = plates == 2 ? (k ? 0.1 : -0.1) : 0.0;
            r.geometry.push_back(geo);
        }
    } else {
        LoadCells lc;
        for (std::size_t i = 0; i < n; ++i) {
            const double a = ap[i] / 0.119, m = ml[i] / 0.2165;  // fractions of the half-sizes
            lc.tl.push_back(150 * (1 + a) * (1 - m)), lc.tr.push_back(150 * (1 + a) * (1 + m));
            lc.bl.push_back(150 * (1 - a) * (1 - m)), lc.br.push_back(150 * (1 - a) * (1 + m));
        }
        r.load_cells = std::move(lc);
    }
    if (shape & 4) {
        ImuData imu;
        imu.fs = fs;
        for (std::size_t i = 0; i < n; ++i) {
            imu.acc_ap.push_back(0.05 * noise(g)), imu.acc_ml.push_back(0.05 * noise(g));
            imu.acc_v.push_back(9.81 + 0.02 * noise(g));
            imu.gyro_ap.push_back(0.01 * noise(g)), imu.gyro_ml.push_back(0.01 * noise(g));
            imu.gyro_v.push_back(0.0);
        }
        r.imu = std::move(imu);
    }
    if (shape & 8)
        for (std::size_t i = 0; i < n; ++i) r.time.push_back(fs > 0 ? static_cast<double>(i) / fs : 0.0);
    // Damage.
    while (b.more() && n > 0) {
        Series* s = channel(r, b.u8());
        const std::size_t i = b.u16() % n;
        const std::uint8_t kind = b.u8(), v = b.u8();
        b.u8();
        if (!s || i >= s->size()) continue;
        double& d = (*s)[i];
        switch (kind % 10) {
            case 0:
                d = std::nan("");
                break;
            case 1:
                d = INFINITY;
                break;
            case 2:
                d = -INFINITY;
                break;
            case 3:
                d = 0.0;
                break;
            case 4:
                d = (v & 1 ? -1 : 1) * 1e300;
                break;
            case 5:
                d = 1e-310;
                break;
            case 6:  // a constant run (saturation, a stuck sensor)
                for (std::size_t j = i; j < std::min(s->size(), i + v); ++j) (*s)[j] = d;
                break;
            case 7:  // a step
                for (std::size_t j = i; j < s->size(); ++j) (*s)[j] += 0.01 * (v - 128);
                break;
            case 8:  // an IMU channel ending early (a file's column cut short)
                if (r.imu && (s == &r.imu->acc_ap || s == &r.imu->acc_ml || s == &r.imu->acc_v ||
                              s == &r.imu->gyro_ap || s == &r.imu->gyro_ml))
                    s->resize(i);
                break;
            default:  // every channel of the row zero (a dropped packet)
                for (unsigned k = 0; k < 32; ++k)
                    if (Series* c = channel(r, k); c && c != &r.time && i < c->size()) (*c)[i] = 0.0;
                break;
        }
    }
    AnalysisOptions opt;
    opt.all_com_methods = (shape & 16) != 0;
    if (shape & 32) opt.conventions = Conventions::preset_prieto1996();
    opt.conventions.trim_s = trim;
    if (shape & 64) opt.height_m = 1.2 + 0.01 * (b.u8() % 100);
    if (shape & 128) opt.mass_kg = 30 + b.u8() % 120;
    const TrialResult res = analyze(r, opt);
    for (const auto& [id, m] : res.measures.items()) {
        if (m.value && !std::isfinite(*m.value)) std::abort();     // a silent non-finite number
        if (!m.value && m.reason.english().empty()) std::abort();  // null without its reason
    }
    return 0;
}
