#include "swaylab/devices/c3d_reader.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

namespace swaylab {

const C3dParameter* C3dFile::param(const std::string& key) const {
    auto it = parameters.find(key);
    return it == parameters.end() ? nullptr : &it->second;
}

namespace {

enum class Proc { Intel, Dec, Sgi };

class Bytes {
  public:
    Bytes(const std::string& b, const std::string& name) : b_(b), name_(name) {}
    void need(std::size_t off, std::size_t n, const char* what) const {
        if (off > b_.size() || n > b_.size() - off)
            throw ReadError(name_, "offset " + std::to_string(off),
                            std::string("truncated file: expected ") + what + " (" + std::to_string(n) +
                                " bytes) but the file has " + std::to_string(b_.size()) + " bytes");
    }
    std::uint8_t u8(std::size_t off) const {
        need(off, 1, "a byte");
        return static_cast<std::uint8_t>(b_[off]);
    }
    std::int8_t i8(std::size_t off) const { return static_cast<std::int8_t>(u8(off)); }
    std::uint16_t u16(std::size_t off) const {
        need(off, 2, "a 16-bit word");
        const auto a = static_cast<std::uint8_t>(b_[off]), c = static_cast<std::uint8_t>(b_[off + 1]);
        return proc == Proc::Sgi ? static_cast<std::uint16_t>(a << 8 | c)
                                 : static_cast<std::uint16_t>(c << 8 | a);
    }
    std::int16_t i16(std::size_t off) const { return static_cast<std::int16_t>(u16(off)); }
    float f32(std::size_t off) const {
        need(off, 4, "a 32-bit float");
        unsigned char c[4];
        std::memcpy(c, b_.data() + off, 4);
        unsigned char le[4];
        if (proc == Proc::Sgi) {
            le[0] = c[3], le[1] = c[2], le[2] = c[1], le[3] = c[0];
        } else if (proc == Proc::Dec) {
            // VAX F-float: word-swapped relative to IEEE, exponent bias 128 and a 0.1f mantissa: ÷4.
            le[0] = c[2], le[1] = c[3], le[2] = c[0], le[3] = c[1];
        } else {
            std::memcpy(le, c, 4);
        }
        float v;
        std::memcpy(&v, le, 4);
        return proc == Proc::Dec ? v / 4.0f : v;
    }
    std::size_t size() const { return b_.size(); }
    // Unchecked forms for the data section, after one need() for all of it.
    std::uint16_t u16Unchecked(std::size_t off) const {
        const auto a = static_cast<std::uint8_t>(b_[off]), c = static_cast<std::uint8_t>(b_[off + 1]);
        return proc == Proc::Sgi ? static_cast<std::uint16_t>(a << 8 | c)
                                 : static_cast<std::uint16_t>(c << 8 | a);
    }
    float f32Unchecked(std::size_t off) const {
        unsigned char c[4], le[4];
        std::memcpy(c, b_.data() + off, 4);
        float v;
        if (proc == Proc::Intel) {
            std::memcpy(&v, c, 4);
            return v;
        }
        if (proc == Proc::Sgi)
            le[0] = c[3], le[1] = c[2], le[2] = c[1], le[3] = c[0];
        else
            le[0] = c[2], le[1] = c[3], le[2] = c[0], le[3] = c[1];
        std::memcpy(&v, le, 4);
        return proc == Proc::Dec ? v / 4.0f : v;
    }
    const std::string& name() const { return name_; }
    Proc proc = Proc::Intel;

  private:
    const std::string& b_;
    std::string name_;
};

std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

void parseParameters(const Bytes& B, std::size_t start, C3dFile& f) {
    const std::size_t blocks = B.u8(start + 2);
    const std::size_t end = std::min(B.size(), start + std::max<std::size_t>(blocks, 1) * 512);
    std::map<int, std::string> groups;
    struct Pending {
        int group;
        std::string name;
        C3dParameter p;
    };
    std::vector<Pending> params;
    std::size_t pos = start + 4;
    for (int guard = 0; guard < 100000 && pos + 2 <= end; ++guard) {
        const int nameLen = std::abs(static_cast<int>(B.i8(pos)));
        const int id = B.i8(pos + 1);
        if (nameLen == 0 || id == 0) break;
        B.need(pos + 2, static_cast<std::size_t>(nameLen) + 2, "a parameter name");
        std::string name;
        for (int i = 0; i < nameLen; ++i)
            name.push_back(static_cast<char>(B.u8(pos + 2 + static_cast<std::size_t>(i))));
        const std::size_t offPos = pos + 2 + static_cast<std::size_t>(nameLen);
        const std::size_t next = B.u16(offPos);
        std::size_t q = offPos + 2;
        if (id < 0) {
            groups[-id] = upper(name);
        } else {
            C3dParameter p;
            p.type = B.i8(q);
            const int nd = B.u8(q + 1);
            if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4)
                throw ReadError(B.name(), "offset " + std::to_string(q),
                                "parameter " + name + ": invalid data type " + std::to_string(p.type) +
                                    " (expected -1, 1, 2 or 4)");
            q += 2;
            std::size_t count = 1;
            for (int d = 0; d < nd; ++d) {
                p.dims.push_back(B.u8(q + static_cast<std::size_t>(d)));
                count *= static_cast<std::size_t>(p.dims.back());
            }
            q += static_cast<std::size_t>(nd);
            const std::size_t esize = static_cast<std::size_t>(std::abs(p.type));
            B.need(q, count * esize, ("the values of parameter " + name).c_str());
            if (p.type == -1) {
                const std::size_t w = nd > 0 ? static_cast<std::size_t>(p.dims[0]) : count;
                std::string all;
                for (std::size_t i = 0; i < count; ++i) all.push_back(static_cast<char>(B.u8(q + i)));
                for (std::size_t i = 0; w > 0 && i < count; i += w) {
                    std::string s = all.substr(i, w);
                    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
                    p.strings.push_back(s);
                }
            } else {
                for (std::size_t i = 0; i < count; ++i) {
                    const std::size_t o = q + i * esize;
                    p.numbers.push_back(p.type == 1   ? static_cast<double>(B.i8(o))
                                        : p.type == 2 ? static_cast<double>(B.i16(o))
                                                      : static_cast<double>(B.f32(o)));
                }
            }
            params.push_back({id, upper(name), std::move(p)});
        }
        if (next == 0) break;
        pos = offPos + next;
    }
    for (auto& e : params) {
        auto g = groups.find(e.group);
        f.parameters[(g == groups.end() ? "?" + std::to_string(e.group) : g->second) + ":" + e.name] =
            std::move(e.p);
    }
}

// Length or moment unit → SI factor (moments are taken as N × the length unit). Returns 0 when the
// text is not a unit we know, so the caller can fall back to the point unit.
double unitFactor(const std::string& u) {
    std::string s;
    for (char c : upper(u))
        if (std::isalpha(static_cast<unsigned char>(c))) s.push_back(c);
    for (const char* pre : {"NT", "N"})  // newton prefix of a moment unit (Nmm, N.mm, ntmm, N·m)
        if (s.size() > std::string(pre).size() && s.rfind(pre, 0) == 0) {
            s = s.substr(std::string(pre).size());
            break;
        }
    if (s == "MM") return 1e-3;
    if (s == "CM") return 1e-2;
    if (s == "M") return 1.0;
    return 0.0;
}

}  // namespace

C3dFile parseC3d(const std::string& bytes, const std::string& name, double fzThreshold) {
    Bytes B(bytes, name);
    C3dFile f;
    B.need(0, 512, "the 512-byte header");
    const std::size_t paramBlock = B.u8(0);
    if (B.u8(1) != 0x50)
        throw ReadError(name, "offset 1",
                        "not a C3D file: expected the key byte 0x50, found " + std::to_string(B.u8(1)));
    if (paramBlock < 2)
        throw ReadError(name, "offset 0", "invalid parameter-section pointer " + std::to_string(paramBlock));
    const std::size_t pstart = (paramBlock - 1) * 512;
    B.need(pstart, 4, "the parameter-section header");
    const int procByte = B.u8(pstart + 3);
    if (procByte == 84)
        B.proc = Proc::Intel, f.processor = "intel";
    else if (procByte == 85)
        B.proc = Proc::Dec, f.processor = "dec";
    else if (procByte == 86)
        B.proc = Proc::Sgi, f.processor = "sgi";
    else
        throw ReadError(
            name, "offset " + std::to_string(pstart + 3),
            "unknown processor type " + std::to_string(procByte) + " (expected 84 Intel, 85 DEC, 86 SGI)");
    f.points = B.u16(2);
    const std::size_t analogTotal = B.u16(4);
    const std::size_t first = B.u16(6), last = B.u16(8);
    const float scale = B.f32(12);
    const std::size_t dataBlock = B.u16(16);
    f.analogPerFrame = B.u16(18);
    f.pointRate = B.f32(20);
    f.floatData = scale < 0;
    parseParameters(B, pstart, f);
    if (last < first)
        throw ReadError(
            name, "offset 8",
            "last frame " + std::to_string(last) + " before first frame " + std::to_string(first));
    f.frames = last - first + 1;
    if (const auto* pf = f.param("POINT:FRAMES"); pf && !pf->numbers.empty() && pf->numbers[0] > 0) {
        // Files with more than 65535 frames store the count here (as unsigned).
        double v = pf->numbers[0];
        if (v < 0) v += 65536;
        if (static_cast<std::size_t>(v) > f.frames) f.frames = static_cast<std::size_t>(v);
    }
    if (const auto* used = f.param("ANALOG:USED"); used && !used->numbers.empty())
        f.analogChannels = static_cast<std::size_t>(std::max(0.0, used->numbers[0]));
    else if (f.analogPerFrame)
        f.analogChannels = analogTotal / f.analogPerFrame;
    // No analog values in the data section (header bytes 4–5), whatever ANALOG:USED says: reading
    // ANALOG:USED channels there would go past each frame's points.
    if (analogTotal == 0) f.analogChannels = 0, f.analogPerFrame = 0;
    const std::size_t word = f.floatData ? 4 : 2;
    const std::size_t perFrame = (f.points * 4 + analogTotal) * word;
    const std::size_t dataStart = (dataBlock ? dataBlock - 1 : 0) * 512;
    if (dataBlock < 2)
        throw ReadError(name, "offset 16", "invalid data-section pointer " + std::to_string(dataBlock));
    if (dataStart > B.size())
        throw ReadError(name, "offset 16", "data section starts beyond the end of the file");
    // Never allocate more than the file can hold.
    if (perFrame > 0 && f.frames > (B.size() - dataStart) / perFrame) {
        const std::size_t fit = (B.size() - dataStart) / perFrame;
        if (fit == 0)
            throw ReadError(name, "offset " + std::to_string(dataStart),
                            "truncated data section: header announces " + std::to_string(f.frames) +
                                " frames of " + std::to_string(perFrame) + " bytes");
        f.declaredFrames = f.frames;
        f.frames = fit;  // a truncated recording is read up to its last complete frame (and flagged)
    }
    if (f.analogChannels * f.analogPerFrame != analogTotal)
        throw ReadError(name, "offset 4",
                        "analog layout inconsistent: " + std::to_string(analogTotal) + " values per frame, " +
                            std::to_string(f.analogChannels) + " channels × " +
                            std::to_string(f.analogPerFrame) + " samples");
    f.analogRate = f.pointRate * static_cast<double>(f.analogPerFrame);
    if (const auto* r = f.param("ANALOG:RATE"); r && !r->numbers.empty() && r->numbers[0] > 0)
        f.analogRate = r->numbers[0];
    // Analog scaling.
    const std::size_t nc = f.analogChannels;
    std::vector<double> off(nc, 0.0), sc(nc, 1.0);
    double gen = 1.0;
    if (const auto* p = f.param("ANALOG:GEN_SCALE"); p && !p->numbers.empty()) gen = p->numbers[0];
    if (const auto* p = f.param("ANALOG:OFFSET"))
        for (std::size_t c = 0; c < nc && c < p->numbers.size(); ++c) off[c] = p->numbers[c];
    if (const auto* p = f.param("ANALOG:SCALE"))
        for (std::size_t c = 0; c < nc && c < p->numbers.size(); ++c) sc[c] = p->numbers[c];
    bool unsignedData = false;
    if (const auto* p = f.param("ANALOG:FORMAT"); p && !p->strings.empty())
        unsignedData = upper(p->strings[0]) == "UNSIGNED";
    if (const auto* p = f.param("ANALOG:LABELS")) f.analogLabels = p->strings;
    f.analogLabels.resize(nc);
    f.analog.assign(nc, Series(f.frames * f.analogPerFrame));
    // The data section was checked to hold every frame: read without per-value bounds checks.
    B.need(dataStart, f.frames * perFrame, "the data section");
    const std::size_t nAnalog = f.analogPerFrame * nc;
    std::vector<double> factor(nc);
    for (std::size_t c = 0; c < nc; ++c) factor[c] = sc[c] * gen;
    for (std::size_t fr = 0; fr < f.frames; ++fr) {
        const std::size_t base = dataStart + fr * perFrame + f.points * 4 * word;
        for (std::size_t k = 0; k < nAnalog; ++k) {
            const std::size_t c = k % nc, sIdx = k / nc;
            const std::size_t o = base + k * word;
            const double raw = f.floatData ? static_cast<double>(B.f32Unchecked(o))
                               : unsignedData
                                   ? static_cast<double>(B.u16Unchecked(o))
                                   : static_cast<double>(static_cast<std::int16_t>(B.u16Unchecked(o)));
            f.analog[c][fr * f.analogPerFrame + sIdx] = (raw - off[c]) * factor[c];
        }
    }
    // Units.
    double posFactor = 1e-3;  // POINT:UNITS default mm
    if (const auto* p = f.param("POINT:UNITS"); p && !p->strings.empty() && unitFactor(p->strings[0]) > 0)
        posFactor = unitFactor(p->strings[0]);
    std::vector<double> chanFactor(nc, 1.0);
    const C3dParameter* units = f.param("ANALOG:UNITS");
    // Force platforms.
    const C3dParameter* used = f.param("FORCE_PLATFORM:USED");
    const std::size_t nplates =
        used && !used->numbers.empty() ? static_cast<std::size_t>(std::max(0.0, used->numbers[0])) : 0;
    if (nplates > 64)
        throw ReadError(name, "FORCE_PLATFORM:USED", "absurd number of plates " + std::to_string(nplates));
    const C3dParameter* type = f.param("FORCE_PLATFORM:TYPE");
    const C3dParameter* chan = f.param("FORCE_PLATFORM:CHANNEL");
    const C3dParameter* corners = f.param("FORCE_PLATFORM:CORNERS");
    const C3dParameter* origin = f.param("FORCE_PLATFORM:ORIGIN");
    const C3dParameter* cal = f.param("FORCE_PLATFORM:CAL_MATRIX");
    const C3dParameter* poly = f.param("FORCE_PLATFORM:FPCOPPOLY");
    for (std::size_t p = 0; p < nplates; ++p) {
        const std::string where = "FORCE_PLATFORM (plate " + std::to_string(p + 1) + ")";
        if (!type || type->numbers.size() <= p || !chan || chan->dims.size() < 2 || !corners ||
            corners->numbers.size() < 12 * (p + 1) || !origin || origin->numbers.size() < 3 * (p + 1))
            throw ReadError(name, where, "missing or incomplete TYPE, CHANNEL, CORNERS or ORIGIN parameters");
        C3dPlate pl;
        pl.type = static_cast<int>(type->numbers[p]);
        const std::size_t nch = pl.type == 3 ? 8 : 6;
        if (pl.type < 1 || pl.type > 4)
            throw ReadError(
                name, where,
                "force platform type " + std::to_string(pl.type) + " is not supported (expected 1–4)");
        const std::size_t rows = static_cast<std::size_t>(chan->dims[0]);
        if (rows < nch || chan->numbers.size() < rows * (p + 1))
            throw ReadError(name, where,
                            "FORCE_PLATFORM:CHANNEL has " + std::to_string(rows) + " rows, type " +
                                std::to_string(pl.type) + " needs " + std::to_string(nch));
        std::vector<const Series*> ch(nch);
        std::vector<double> fac(nch, 1.0);
        for (std::size_t k = 0; k < nch; ++k) {
            const int idx = static_cast<int>(chan->numbers[p * rows + k]) - 1;
            if (idx < 0 || static_cast<std::size_t>(idx) >= nc)
                throw ReadError(name, where,
                                "channel " + std::to_string(idx + 1) + " does not exist (" +
                                    std::to_string(nc) + " analog channels)");
            ch[k] = &f.analog[static_cast<std::size_t>(idx)];
            // Unit of this channel: forces N; moments and positions per ANALOG:UNITS (else the point unit).
            std::string u = units && static_cast<std::size_t>(idx) < units->strings.size()
                                ? units->strings[static_cast<std::size_t>(idx)]
                                : "";
            const bool isForce = pl.type == 3 || k < 3;
            const double uf = unitFactor(u);
            fac[k] = isForce ? 1.0 : (uf > 0 ? uf : posFactor);
        }
        Eigen::Vector3d c[4];
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 3; ++j) {
                c[i][j] =
                    corners->numbers[p * 12 + static_cast<std::size_t>(i) * 3 + static_cast<std::size_t>(j)] *
                    posFactor;
                pl.corners[i][j] = c[i][j];
            }
        const Eigen::Vector3d centre = (c[0] + c[1] + c[2] + c[3]) / 4.0;
        Eigen::Vector3d ax = c[0] - c[1], ay = c[0] - c[3];
        Eigen::Vector3d az = ax.cross(ay);
        ay = az.cross(ax);
        if (ax.norm() == 0 || ay.norm() == 0 || az.norm() == 0)
            throw ReadError(name, where,
                            "degenerate FORCE_PLATFORM:CORNERS (the four corners must span a rectangle)");
        Eigen::Matrix3d R;
        R.col(0) = ax.normalized();
        R.col(1) = ay.normalized();
        R.col(2) = az.normalized();
        for (int i = 0; i < 3; ++i) {
            pl.centre[i] = centre[i];
            for (int j = 0; j < 3; ++j) pl.axes[i][j] = R(j, i);
        }
        Eigen::Vector3d o(origin->numbers[p * 3] * posFactor, origin->numbers[p * 3 + 1] * posFactor,
                          origin->numbers[p * 3 + 2] * posFactor);
        if (pl.type == 1) o.x() = o.y() = 0.0;
        if (o.z() > 0) o = -o;  // ORIGIN sign convention: normalised so that the transducer lies below
        Eigen::Matrix<double, 6, 6> calM = Eigen::Matrix<double, 6, 6>::Identity();
        if (pl.type == 4) {
            if (!cal || cal->dims.size() < 3 || cal->dims[0] != 6 || cal->dims[1] != 6 ||
                static_cast<std::size_t>(cal->dims[2]) <= p || cal->numbers.size() < 36 * (p + 1))
                throw ReadError(name, where, "type 4 needs FORCE_PLATFORM:CAL_MATRIX (6×6 per plate)");
            const std::size_t skip = 36;
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j)
                    calM(i, j) = cal->numbers[skip * p + static_cast<std::size_t>(j) * 6 +
                                              static_cast<std::size_t>(i)];
        }
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) pl.cal[i][j] = calM(i, j);
        std::vector<double> cp(12, 0.0);
        if (pl.type == 3 && poly && poly->numbers.size() >= 12 * (p + 1))
            std::copy_n(poly->numbers.begin() + static_cast<std::ptrdiff_t>(12 * p), 12, cp.begin());
        const std::size_t n = f.frames * f.analogPerFrame;
        for (Series* s : {&pl.fx, &pl.fy, &pl.fz, &pl.mx, &pl.my, &pl.mz, &pl.copx, &pl.copy, &pl.copz,
                          &pl.tz, &pl.tzx, &pl.tzy, &pl.tzz})
            s->resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            Eigen::Vector3d F, M, cop(0, 0, 0), tzVec(0, 0, 0);
            double tzv = 0;
            if (pl.type == 1) {
                // Fx Fy Fz COPx COPy Tz in plate axes.
                F = {(*ch[0])[i], (*ch[1])[i], (*ch[2])[i]};
                cop = {(*ch[3])[i] * fac[3], (*ch[4])[i] * fac[4], 0.0};
                tzv = (*ch[5])[i] * fac[5];
                tzVec = {0, 0, tzv};
                M = F.cross(cop) -
                    Eigen::Vector3d(0, 0, tzv);  // moment about the surface centre (ezc3d convention)
            } else {
                if (pl.type == 3) {
                    double vv[8];
                    for (int k = 0; k < 8; ++k) vv[k] = (*ch[static_cast<std::size_t>(k)])[i];
                    // Kistler: fx12 fx34 fy14 fy23 fz1 fz2 fz3 fz4; ORIGIN = (a, b, az0).
                    F = {vv[0] + vv[1], vv[2] + vv[3], vv[4] + vv[5] + vv[6] + vv[7]};
                    M = {o.y() * (vv[4] + vv[5] - vv[6] - vv[7]), o.x() * (vv[5] + vv[6] - vv[4] - vv[7]),
                         o.y() * (vv[1] - vv[0]) + o.x() * (vv[2] - vv[3])};
                    M += F.cross(Eigen::Vector3d(0, 0, o.z()));
                } else {
                    Eigen::Matrix<double, 6, 1> d;
                    for (int k = 0; k < 6; ++k) d[k] = (*ch[static_cast<std::size_t>(k)])[i];
                    if (pl.type == 4) d = calM * d;
                    F = d.head<3>();
                    M = d.tail<3>();
                    for (int k = 0; k < 3; ++k) M[k] *= fac[3 + static_cast<std::size_t>(k)];
                    M += F.cross(o);  // transfer to the surface centre
                }
                if (std::abs(F.z()) > 0) cop = {-M.y() / F.z(), M.x() / F.z(), 0.0};
                if (pl.type == 3) {
                    // FPCOPPOLY coefficients apply to the COP in the file's length unit (mm as a rule).
                    const double x = cop.x() / posFactor, y = cop.y() / posFactor;
                    const double dx = (cp[0] * std::pow(y, 4) + cp[1] * y * y + cp[2]) * x * x * x +
                                      (cp[3] * std::pow(y, 4) + cp[4] * y * y + cp[5]) * x;
                    const double dy = (cp[6] * std::pow(x, 4) + cp[7] * x * x + cp[8]) * y * y * y +
                                      (cp[9] * std::pow(x, 4) + cp[10] * x * x + cp[11]) * y;
                    cop.x() -= dx * posFactor;
                    cop.y() -= dy * posFactor;
                }
                tzVec = M + F.cross(cop);
                tzv = tzVec.z();
            }
            const Eigen::Vector3d Fl = R * F, Ml = R * M;
            pl.fx[i] = Fl.x(), pl.fy[i] = Fl.y(), pl.fz[i] = Fl.z();
            pl.mx[i] = Ml.x(), pl.my[i] = Ml.y(), pl.mz[i] = Ml.z();
            if (std::abs(F.z()) >= fzThreshold) {
                const Eigen::Vector3d cl = R * cop + centre, tl = R * tzVec;
                pl.copx[i] = cl.x(), pl.copy[i] = cl.y(), pl.copz[i] = cl.z();
                pl.tz[i] = tzv;
                pl.tzx[i] = tl.x(), pl.tzy[i] = tl.y(), pl.tzz[i] = tl.z();
            } else {
                pl.copx[i] = pl.copy[i] = pl.copz[i] = pl.tz[i] = std::nan("");
                pl.tzx[i] = pl.tzy[i] = pl.tzz[i] = std::nan("");
            }
        }
        f.plates.push_back(std::move(pl));
    }
    return f;
}

Recording readC3d(const std::string& path, const ReadOptions& opt) {
    const std::string bytes = readFileBytes(path, opt.max_bytes);
    const C3dFile f = parseC3d(bytes, path, 20.0);
    if (f.plates.empty()) throw ReadError(path, "FORCE_PLATFORM:USED", "no force platform in this C3D file");
    Recording r;
    r.fs = f.analogRate;
    const std::size_t n = f.plates.front().fz.size();
    r.time.resize(n);
    for (std::size_t i = 0; i < n; ++i) r.time[i] = static_cast<double>(i) / r.fs;
    r.metadata["source.format"] = "c3d";
    r.metadata["source.file"] = path;
    r.metadata["c3d.processor"] = f.processor;
    r.metadata["c3d.data"] = f.floatData ? "float" : "integer";
    if (f.declaredFrames) {  // the analysis flags it (quality "truncated")
        r.metadata["source.frames_read"] = std::to_string(f.frames);
        r.metadata["source.frames_declared"] = std::to_string(f.declaredFrames);
    }
    // Internal frame from the first plate: up = the plate normal pointing away from the floor
    // (the loaded side: the vertical force on the plate then points down), ap = lab X projected.
    const C3dPlate& p0 = f.plates.front();
    Eigen::Vector3d nrm(p0.axes[2][0], p0.axes[2][1], p0.axes[2][2]);
    // The lab's vertical is the lab axis closest to the plate normal. The stored force is the reaction
    // on the subject when its mean component along that vertical points up, else the action.
    int vIdx = 0;
    for (int k = 1; k < 3; ++k)
        if (std::abs(nrm[k]) > std::abs(nrm[vIdx])) vIdx = k;
    Eigen::Vector3d up = Eigen::Vector3d::Zero();
    up[vIdx] = 1.0;
    const Series& vert = vIdx == 0 ? p0.fx : vIdx == 1 ? p0.fy : p0.fz;
    double meanV = 0;
    for (double v : vert) meanV += std::isfinite(v) ? v : 0.0;
    const bool reaction = meanV > 0;
    Eigen::Vector3d apAxis = Eigen::Vector3d::UnitX();
    if (vIdx == 0) apAxis = Eigen::Vector3d::UnitY();
    apAxis = (apAxis - apAxis.dot(up) * up).normalized();
    const Eigen::Vector3d mlAxis = apAxis.cross(up);  // (ap, v, ml) right-handed
    r.metadata["c3d.frame"] = std::string("ap = lab ") + (vIdx == 0 ? "Y" : "X") + ", up = lab " +
                              "XYZ"[vIdx] + ", ml = ap × up; force stored as " +
                              (reaction ? "reaction" : "action");
    r.cop_ap.assign(n, std::nan(""));
    r.cop_ml.assign(n, std::nan(""));
    Series sumFz(n, 0.0), sumAp(n, 0.0), sumMl(n, 0.0);
    for (std::size_t p = 0; p < f.plates.size(); ++p) {
        const C3dPlate& pl = f.plates[p];
        const std::string pre = "fp" + std::to_string(p + 1) + "_";
        r.extra.push_back({pre + "fx", "N", pl.fx});
        r.extra.push_back({pre + "fy", "N", pl.fy});
        r.extra.push_back({pre + "fz", "N", pl.fz});
        r.extra.push_back({pre + "mx", "N.m", pl.mx});
        r.extra.push_back({pre + "my", "N.m", pl.my});
        r.extra.push_back({pre + "mz", "N.m", pl.mz});
        r.extra.push_back({pre + "copx", "m", pl.copx});
        r.extra.push_back({pre + "copy", "m", pl.copy});
        r.extra.push_back({pre + "copz", "m", pl.copz});
        r.extra.push_back({pre + "tz", "N.m", pl.tz});
        // Internal six-axis: force applied by the subject in (ap, ml, down), moments about the surface
        // centre.
        const double s = reaction ? -1.0 : 1.0;  // → action
        SixAxis six;
        for (Series* x : {&six.fx, &six.fy, &six.fz, &six.mx, &six.my, &six.mz}) x->resize(n);
        const Eigen::Vector3d down = -up;
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector3d F(pl.fx[i], pl.fy[i], pl.fz[i]), M(pl.mx[i], pl.my[i], pl.mz[i]);
            six.fx[i] = s * F.dot(apAxis);
            six.fy[i] = s * F.dot(mlAxis);
            six.fz[i] = s * F.dot(down);
            six.mx[i] = s * M.dot(apAxis);
            six.my[i] = s * M.dot(mlAxis);
            six.mz[i] = s * M.dot(down);
            if (std::isfinite(pl.copx[i])) {
                const Eigen::Vector3d c(pl.copx[i], pl.copy[i], pl.copz[i]);
                const double w = std::abs(six.fz[i]);
                sumFz[i] += w;
                sumAp[i] += w * c.dot(apAxis);
                sumMl[i] += w * c.dot(mlAxis);
            }
        }
        PlateGeometry g;
        const Eigen::Vector3d ctr(pl.centre[0], pl.centre[1], pl.centre[2]);
        g.centre_ap = ctr.dot(apAxis);
        g.centre_ml = ctr.dot(mlAxis);
        g.length_ap = std::abs((Eigen::Vector3d(pl.corners[0][0], pl.corners[0][1], pl.corners[0][2]) -
                                Eigen::Vector3d(pl.corners[1][0], pl.corners[1][1], pl.corners[1][2]))
                                   .dot(apAxis));
        r.plates.push_back(std::move(six));
        r.geometry.push_back(g);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (sumFz[i] > 0) {
            r.cop_ap[i] = sumAp[i] / sumFz[i];
            r.cop_ml[i] = sumMl[i] / sumFz[i];
        }
    (void)opt;
    return r;
}

}  // namespace swaylab
