#include "text_layouts.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace swaylab::text {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(std::string_view s) {
    const auto b = s.find_first_not_of(" \t\r\"'");
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\"'");
    return std::string(s.substr(b, e - b + 1));
}

std::optional<double> parseNumber(std::string_view f) {
    if (f.empty()) return std::nan("");
    const char* b = f.data();
    const char* e = b + f.size();
    if (*b == '+') ++b;
    double v = 0;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec == std::errc() && p == e) return v;
    if (ec == std::errc::result_out_of_range && p == e) return std::nan("");
    const std::string l = text::lower(std::string(f));
    if (l == "nan" || l == "na") return std::nan("");
    if (l == "inf" || l == "+inf" || l == "infinity") return INFINITY;
    if (l == "-inf" || l == "-infinity") return -INFINITY;
    return std::nullopt;
}

Header parseHeader(std::string_view cell) {
    Header h;
    h.raw = trim(cell);
    std::string s = h.raw;
    for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
        const auto a = s.rfind(open);
        const auto b = s.rfind(close);
        if (a != std::string::npos && b != std::string::npos && b > a) {
            h.unit = trim(std::string_view(s).substr(a + 1, b - a - 1));
            s = trim(std::string_view(s).substr(0, a));
            break;
        }
    }
    h.name = lower(s);
    return h;
}

const std::vector<std::pair<std::string, std::vector<std::string>>>& roleAliases() {
    static const std::vector<std::pair<std::string, std::vector<std::string>>> a = {
        {"time", {"time", "t", "time_s", "seconds"}},
        {"fx", {"fx"}},
        {"fy", {"fy"}},
        {"fz", {"fz"}},
        {"mx", {"mx"}},
        {"my", {"my"}},
        {"mz", {"mz"}},
        // BDS/AMTI: COPx is ap, COPy is ml.
        {"cop_ap", {"cop_ap", "copap", "copx", "cop_x"}},
        {"cop_ml", {"cop_ml", "copml", "copy", "cop_y"}},
        {"acc_ap", {"acc_ap", "accap"}},
        {"acc_ml", {"acc_ml", "accml"}},
        {"acc_v", {"acc_v", "accv"}},
        {"gyro_ap", {"gyro_ap", "gyroap"}},
        {"gyro_ml", {"gyro_ml", "gyroml"}},
        {"gyro_v", {"gyro_v", "gyrov"}},
    };
    return a;
}

char roleKind(const std::string& role) {
    if (role == "time") return 't';
    if (role[0] == 'f') return 'F';
    if (role[0] == 'm') return 'M';
    if (role.rfind("cop", 0) == 0) return 'L';
    if (role.rfind("acc", 0) == 0) return 'A';
    return 'G';
}

std::optional<double> unitFactor(char kind, std::string u) {
    u = lower(trim(u));
    u.erase(std::remove(u.begin(), u.end(), ' '), u.end());
    for (const std::string sep : {"·", "*", "."})
        for (auto p = u.find(sep); p != std::string::npos; p = u.find(sep)) u.erase(p, sep.size());
    switch (kind) {
        case 't':
            if (u.empty() || u == "s" || u == "sec") return 1.0;
            if (u == "ms") return 1e-3;
            return std::nullopt;
        case 'F':
            if (u.empty() || u == "n") return 1.0;
            if (u == "kn") return 1e3;
            if (u == "lbf") return 4.4482216152605;
            return std::nullopt;
        case 'M':
            if (u.empty() || u == "nm") return 1.0;
            if (u == "nmm") return 1e-3;
            if (u == "ncm") return 1e-2;
            if (u == "knm") return 1e3;
            return std::nullopt;
        case 'L':
            if (u.empty() || u == "m") return 1.0;
            if (u == "cm") return 1e-2;
            if (u == "mm") return 1e-3;
            return std::nullopt;
        case 'A':
            if (u.empty() || u == "m/s^2" || u == "m/s2" || u == "m/s²" || u == "ms-2" || u == "ms^-2")
                return 1.0;
            if (u == "g") return 9.80665;
            if (u == "mg") return 9.80665e-3;
            return std::nullopt;
        case 'G':
            if (u.empty() || u == "rad/s") return 1.0;
            if (u == "deg/s" || u == "°/s" || u == "dps") return std::numbers::pi / 180.0;
            return std::nullopt;
    }
    return std::nullopt;
}

const char* expectedUnits(char kind) {
    switch (kind) {
        case 't':
            return "s|ms";
        case 'F':
            return "N|kN|lbf";
        case 'M':
            return "N.m|N.mm|N.cm|kN.m";
        case 'L':
            return "m|cm|mm";
        case 'A':
            return "m/s^2|g|mg";
        default:
            return "rad/s|deg/s";
    }
}

namespace {
// The PDS columns: per plate (R, L, NET) the reaction force, the COP and (R, L) the free moment.
struct PdsNames {
    std::string grf[3], cop[3], freeMoment;  // X, Y, Z
};
PdsNames pdsNames(const std::string& plate) {
    PdsNames n;
    const char* axes[] = {"_x", "_y", "_z"};
    const bool net = plate == "net";
    for (int a = 0; a < 3; ++a) {
        n.grf[a] = (net ? "grfnet" : plate + "grf") + axes[a];
        n.cop[a] = (net ? "copnet" : plate + "cop") + axes[a];
    }
    if (!net) n.freeMoment = plate + "freemoment_y";
    return n;
}
int columnOf(const std::vector<Header>& h, const std::string& name) {
    for (std::size_t c = 0; c < h.size(); ++c)
        if (h[c].name == name) return static_cast<int>(c);
    return -1;
}
}  // namespace

PdsLayout recognisePds(const std::vector<Header>& headers) {
    PdsLayout l;
    l.taken.assign(headers.size(), false);
    // Recognised by its net COP: COPNET_X and COPNET_Z (no other layout names a column so).
    if (columnOf(headers, "copnet_x") < 0 || columnOf(headers, "copnet_z") < 0) return l;
    l.present = true;
    for (const char* plate : {"r", "l", "net"}) {
        const PdsNames n = pdsNames(plate);
        for (int a = 0; a < 3; ++a)
            for (const std::string* name : {&n.grf[a], &n.cop[a]})
                if (const int c = columnOf(headers, *name); c >= 0)
                    l.taken[static_cast<std::size_t>(c)] = true;
        if (const int c = columnOf(headers, n.freeMoment); c >= 0)
            l.taken[static_cast<std::size_t>(c)] = true;
    }
    return l;
}

void applyPds(const std::vector<Header>& headers, std::vector<Series>& cols, Recording& r) {
    auto col = [&](const std::string& name) -> Series* {
        const int c = columnOf(headers, name);
        return c >= 0 ? &cols[static_cast<std::size_t>(c)] : nullptr;
    };
    for (const char* plate : {"r", "l"}) {
        const PdsNames n = pdsNames(plate);
        Series *gx = col(n.grf[0]), *gy = col(n.grf[1]), *gz = col(n.grf[2]);
        Series *cx = col(n.cop[0]), *cz = col(n.cop[2]);
        if (!gx || !gy || !gz || !cx || !cz) continue;  // a plate needs its force and COP
        const Series* tfree = col(n.freeMoment);
        const std::size_t len = gy->size();
        SixAxis s;
        for (Series* v : {&s.fx, &s.fy, &s.fz, &s.mx, &s.my, &s.mz}) v->resize(len);
        for (std::size_t i = 0; i < len; ++i) {
            // Reaction on the subject (X ap, Y up, Z ml) → action on the plate (x ap, y ml, z down).
            s.fx[i] = -(*gx)[i];
            s.fy[i] = -(*gz)[i];
            s.fz[i] = (*gy)[i];
            const double ap = (*cx)[i], ml = (*cz)[i];
            // Moments about the lab origin on the surface: COP = (−My, Mx)/Fz.
            s.mx[i] = ml * s.fz[i];
            s.my[i] = -ap * s.fz[i];
            // The reaction's free moment about up is the subject's about down.
            s.mz[i] = (tfree ? (*tfree)[i] : 0.0) + (ap * s.fy[i] - ml * s.fx[i]);
        }
        r.plates.push_back(std::move(s));
        r.geometry.push_back(PlateGeometry{});  // the COPs are in the lab frame already
        r.metadata[std::string("plate.") + std::to_string(r.plates.size() - 1) + ".name"] =
            plate[0] == 'r' ? "right foot" : "left foot";
    }
    const PdsNames net = pdsNames("net");
    r.cop_ap = std::move(*col(net.cop[0]));
    r.cop_ml = std::move(*col(net.cop[2]));
    // Kept, not analysed: the net force (the plates' sum) and the vertical COP coordinates.
    for (const std::string* name : {&net.grf[0], &net.grf[1], &net.grf[2], &net.cop[1]})
        if (Series* v = col(*name)) {
            const int c = columnOf(headers, *name);
            r.extra.push_back(
                {headers[static_cast<std::size_t>(c)].raw, *name == net.cop[1] ? "m" : "N", std::move(*v)});
        }
    for (const char* plate : {"r", "l"}) {
        const PdsNames n = pdsNames(plate);
        if (Series* v = col(n.cop[1])) {
            const int c = columnOf(headers, n.cop[1]);
            r.extra.push_back({headers[static_cast<std::size_t>(c)].raw, "m", std::move(*v)});
        }
    }
    r.metadata["plate.convention"] =
        "PDS (dos Santos et al. 2017): lab frame X = ap, Y = up, Z = ml (right); ground reaction forces "
        "on the subject, COP in metres; converted to forces applied by the subject in x = ap, y = ml, "
        "z = down; the net COP (COPNET_X, COPNET_Z) analysed as given";
}

std::string layoutName(const std::vector<Header>& headers, bool pds) {
    if (pds) return "pds";
    std::string all;
    for (const auto& h : headers) all += h.raw + " ";
    if (all == "Time[s] Fx[N] Fy[N] Fz[N] Mx[Nm] My[Nm] Mz[Nm] COPx[cm] COPy[cm] ") return "bds";
    return {};
}

}  // namespace swaylab::text
