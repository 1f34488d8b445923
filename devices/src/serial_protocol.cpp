#include "swaylab/devices/serial_protocol.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

namespace swaylab::serial {

namespace {

constexpr double kStandardGravity = 9.80665;  // [m/s²], for kg-force and g
constexpr double kPi = 3.14159265358979323846;

enum class Role { LoadCell, Force, Moment, Acc, Gyro };

struct Known {
    const char* name;
    Role role;
};
constexpr Known kChannels[] = {
    {"tl", Role::LoadCell}, {"tr", Role::LoadCell},  {"bl", Role::LoadCell},  {"br", Role::LoadCell},
    {"fx", Role::Force},    {"fy", Role::Force},     {"fz", Role::Force},     {"mx", Role::Moment},
    {"my", Role::Moment},   {"mz", Role::Moment},    {"acc_ap", Role::Acc},   {"acc_ml", Role::Acc},
    {"acc_v", Role::Acc},   {"gyro_ap", Role::Gyro}, {"gyro_ml", Role::Gyro}, {"gyro_v", Role::Gyro},
};

std::optional<Role> roleOf(std::string_view name) {
    for (const Known& k : kChannels)
        if (name == k.name) return k.role;
    return std::nullopt;
}

struct Unit {
    const char* unit;
    double to_si;
};
// docs/serial-protocol.md §3, "Units".
const std::vector<Unit>& unitsOf(Role r) {
    static const std::vector<Unit> force = {{"N", 1.0},
                                            {"kN", 1000.0},
                                            {"kg", kStandardGravity},
                                            {"kgf", kStandardGravity},
                                            {"lbf", 4.4482216152605}};
    static const std::vector<Unit> moment = {
        {"N.m", 1.0}, {"Nm", 1.0}, {"N.mm", 1e-3}, {"Nmm", 1e-3}, {"lbf.in", 0.1129848290276167}};
    static const std::vector<Unit> acc = {
        {"m/s^2", 1.0}, {"m/s2", 1.0}, {"g", kStandardGravity}, {"mg", kStandardGravity * 1e-3}};
    static const std::vector<Unit> gyro = {{"rad/s", 1.0}, {"deg/s", kPi / 180.0}, {"dps", kPi / 180.0}};
    switch (r) {
        case Role::LoadCell:
        case Role::Force:
            return force;
        case Role::Moment:
            return moment;
        case Role::Acc:
            return acc;
        case Role::Gyro:
            break;
    }
    return gyro;
}

std::string unitList(Role r) {
    std::string s;
    for (const Unit& u : unitsOf(r)) s += (s.empty() ? "" : ", ") + std::string(u.unit);
    return s;
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// The number grammar of §1: [-]digits[.digits][(e|E)[+|-]1-3 digits], at most 24 characters.
std::optional<double> number(std::string_view s) {
    if (s.empty() || s.size() > 24) return std::nullopt;
    std::size_t i = 0;
    if (s[i] == '-') ++i;
    const std::size_t intStart = i;
    while (i < s.size() && isDigit(s[i])) ++i;
    if (i == intStart) return std::nullopt;
    if (i < s.size() && s[i] == '.') {
        const std::size_t f = ++i;
        while (i < s.size() && isDigit(s[i])) ++i;
        if (i == f) return std::nullopt;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        const std::size_t e = i;
        while (i < s.size() && isDigit(s[i])) ++i;
        if (i == e || i - e > 3) return std::nullopt;
    }
    if (i != s.size()) return std::nullopt;
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> out;
    std::size_t b = 0;
    for (std::size_t i = 0; i <= s.size(); ++i)
        if (i == s.size() || s[i] == sep) {
            out.push_back(s.substr(b, i - b));
            b = i + 1;
        }
    return out;
}

std::string str(std::string_view s) {
    return std::string(s);
}

// "<ap>x<ml>" [m], both positive.
bool pair(std::string_view v, std::optional<double>& a, std::optional<double>& b) {
    const auto x = v.find('x');
    if (x == std::string_view::npos) return false;
    a = number(v.substr(0, x));
    b = number(v.substr(x + 1));
    return a && b && *a > 0 && *b > 0 && *a < 10 && *b < 10;
}

// "name[unit]:resolution" (v2) or "name[unit]" / "name" (v1).
std::string channel(std::string_view c, int version, Channel& out) {
    const auto open = c.find('[');
    const auto close = c.find(']');
    const bool hasUnit = open != std::string_view::npos;
    if (hasUnit && (close == std::string_view::npos || close < open))
        return "channel '" + str(c) + "': expected name[unit]" + (version == 2 ? ":resolution" : "");
    out.name = str(c.substr(0, hasUnit ? open : c.find(':')));
    for (char& ch : out.name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (out.name.empty()) return "a channel without a name";
    const auto role = roleOf(out.name);
    if (!role) {
        std::string known;
        for (const Known& k : kChannels) known += (known.empty() ? "" : " ") + std::string(k.name);
        return "unknown channel '" + out.name + "' (known: " + known + ")";
    }
    out.unit = hasUnit ? str(c.substr(open + 1, close - open - 1)) : std::string();
    const std::string_view rest = hasUnit ? c.substr(close + 1) : c.substr(out.name.size());
    if (version == 2) {
        if (!hasUnit) return "channel " + out.name + ": no unit (expected " + out.name + "[unit]:resolution)";
        if (rest.size() < 2 || rest[0] != ':' || !number(rest.substr(1)) || !(*number(rest.substr(1)) > 0))
            return "channel " + out.name + ": no resolution (expected " + out.name + "[" + out.unit +
                   "]:resolution, a number > 0)";
    } else if (!rest.empty()) {
        return "channel '" + str(c) + "': expected name[unit]";
    }
    if (out.unit.empty() && version == 1) {
        out.to_si = 1.0;  // v1: SI when no unit is given
    } else {
        const auto& units = unitsOf(*role);
        const auto u =
            std::find_if(units.begin(), units.end(), [&](const Unit& x) { return out.unit == x.unit; });
        if (u == units.end())
            return "channel " + out.name + ": unit '" + out.unit +
                   "' is not known (accepted: " + unitList(*role) + ")";
        out.to_si = u->to_si;
    }
    if (version == 2) out.resolution = *number(rest.substr(1)) * out.to_si;
    return {};
}

std::string channels(std::string_view list, int version, Stream& s) {
    for (std::string_view c : split(list, ';')) {
        Channel ch;
        if (std::string e = channel(c, version, ch); !e.empty()) return e;
        s.channels.push_back(std::move(ch));
    }
    if (s.channels.size() > kMaxChannels)
        return "more than " + std::to_string(kMaxChannels) + " channels in one stream";
    return {};
}

// The sets of §3: load cells all four; six axes fx fy fz mx my (+ mz); IMU the three acc (+ gyro).
std::string checkSets(const Header& h) {
    std::set<std::string> names;
    std::vector<const Channel*> all;
    for (const Stream* s : {&h.plate, &h.imu})
        for (const Channel& c : s->channels) {
            if (!names.insert(c.name).second) return "channel " + c.name + " is declared twice";
            all.push_back(&c);
        }
    if (!h.one_stream) {
        for (const Channel& c : h.plate.channels)
            if (const Role r = *roleOf(c.name); r == Role::Acc || r == Role::Gyro)
                return "channel " + c.name + " is an IMU channel: it belongs in ICH, not PCH";
        for (const Channel& c : h.imu.channels)
            if (const Role r = *roleOf(c.name); r != Role::Acc && r != Role::Gyro)
                return "channel " + c.name + " is a plate channel: it belongs in PCH, not ICH";
    }
    auto missing = [&](std::initializer_list<const char*> want) {
        std::string m;
        for (const char* w : want)
            if (!names.count(w)) m += (m.empty() ? "" : " ") + std::string(w);
        return m;
    };
    auto any = [&](std::initializer_list<const char*> of) {
        return std::any_of(of.begin(), of.end(), [&](const char* n) { return names.count(n) > 0; });
    };
    const bool cells = any({"tl", "tr", "bl", "br"});
    const bool six = any({"fx", "fy", "fz", "mx", "my", "mz"});
    if (cells && six) return "a plate has either load cells (tl tr bl br) or six axes (fx ... mz), not both";
    if (cells)
        if (const auto m = missing({"tl", "tr", "bl", "br"}); !m.empty())
            return "load cells incomplete: missing " + m + " (four load cells need tl tr bl br)";
    if (six)
        if (const auto m = missing({"fx", "fy", "fz", "mx", "my"}); !m.empty())
            return "six-axis plate incomplete: missing " + m +
                   " (a six-axis plate needs fx fy fz mx my, mz optional)";
    if (any({"acc_ap", "acc_ml", "acc_v", "gyro_ap", "gyro_ml", "gyro_v"})) {
        if (const auto m = missing({"acc_ap", "acc_ml", "acc_v"}); !m.empty())
            return "IMU incomplete: missing " + m + " (an IMU needs acc_ap acc_ml acc_v)";
        if (any({"gyro_ap", "gyro_ml", "gyro_v"}))
            if (const auto m = missing({"gyro_ap", "gyro_ml", "gyro_v"}); !m.empty())
                return "IMU gyroscope incomplete: missing " + m + " (the three gyro_ channels, or none)";
    }
    if (!cells && !six && !h.hasImu()) return "no channels";
    if (h.version == 2) {
        if (cells && !h.cells_ap_m) return "load cells without CELLS=<ap>x<ml> (their distances, m)";
        if (six && !h.depth_m) return "a six-axis plate without DEPTH=<m> (the transducer origin's depth)";
        if (h.plate.present() && !(h.plate.rate_hz > 0)) return "plate channels without PLATE=<Hz>";
        if (h.imu.present() && !(h.imu.rate_hz > 0)) return "IMU channels without IMU=<Hz>";
        if (h.plate.rate_hz > 0 && !h.plate.present()) return "PLATE= without PCH= channels";
        if (h.imu.rate_hz > 0 && !h.imu.present()) return "IMU= without ICH= channels";
    }
    return {};
}

bool rateOk(std::optional<double> r) {
    return r && *r >= 1 && *r <= kMaxRateHz;
}

Line headerLine(std::string_view line, bool checked) {
    Line l;
    l.kind = Line::BadHeader;
    Header& h = l.header;
    const auto parts = split(line, ',');
    if (parts.size() < 3 || (parts[1] != "1" && parts[1] != "2")) {
        l.error = "header: expected #SWAYLAB,2,<fields>*hh or #SWAYLAB,1,RATE=<Hz>,CHANNELS=...";
        return l;
    }
    h.version = parts[1] == "2" ? 2 : 1;
    if (h.version == 2 && !checked) {
        l.error = "header: a version-2 header ends with *hh (its checksum)";
        return l;
    }
    h.text = str(line);
    std::set<std::string> seen;
    for (std::size_t i = 2; i < parts.size(); ++i) {
        const std::string_view f = parts[i];
        const auto eq = f.find('=');
        const std::string key = str(f.substr(0, eq));
        const std::string_view v = eq == std::string_view::npos ? std::string_view() : f.substr(eq + 1);
        if (eq == std::string_view::npos) {
            l.error = "header: field '" + str(f) + "' is not KEY=VALUE";
            return l;
        }
        if (!seen.insert(key).second) {
            l.error = "header: " + key + " given twice";
            return l;
        }
        std::string e;
        if (h.version == 1) {
            if (key == "RATE") {
                h.plate.rate_hz = number(v).value_or(0);
                if (!rateOk(number(v))) e = "RATE must be a number of Hz in [1, 10000]";
            } else if (key == "CHANNELS") {
                e = channels(v, 1, h.plate);
            }  // version 1 ignored other keys: still ignored
        } else if (key == "DEVICE") {
            if (v.empty() || v.size() > 64 || v.find_first_of(";=*") != std::string_view::npos ||
                std::any_of(v.begin(), v.end(), [](char c) { return c < 0x20 || c > 0x7e; }))
                e = "DEVICE must be 1 to 64 printable characters without ; = *";
            h.device = str(v);
        } else if (key == "PLATE" || key == "IMU") {
            if (!rateOk(number(v))) e = key + " must be a number of Hz in [1, 10000]";
            (key == "PLATE" ? h.plate : h.imu).rate_hz = number(v).value_or(0);
        } else if (key == "PCH" || key == "ICH") {
            e = channels(v, 2, key == "PCH" ? h.plate : h.imu);
        } else if (key == "CELLS") {
            if (!pair(v, h.cells_ap_m, h.cells_ml_m))
                e = "CELLS must be <ap>x<ml> in metres, each in (0, 10)";
        } else if (key == "SIZE") {
            if (!pair(v, h.size_ap_m, h.size_ml_m)) e = "SIZE must be <ap>x<ml> in metres, each in (0, 10)";
        } else if (key == "DEPTH") {
            h.depth_m = number(v);
            if (!h.depth_m || *h.depth_m < 0 || *h.depth_m > 1)
                e = "DEPTH must be a number of metres in [0, 1]";
        } else if (key == "IMU_HEIGHT") {
            h.imu_height_m = number(v);
            if (!h.imu_height_m || *h.imu_height_m <= 0 || *h.imu_height_m > 3)
                e = "IMU_HEIGHT must be a number of metres in (0, 3]";
        } else {
            e = "unknown field " + key + " (known: DEVICE PLATE PCH IMU ICH CELLS DEPTH SIZE IMU_HEIGHT)";
        }
        if (!e.empty()) {
            l.error = "header: " + e;
            return l;
        }
    }
    if (h.version == 1) {
        h.one_stream = true;
        if (!(h.plate.rate_hz > 0) || h.plate.channels.empty()) {
            l.error = "header: RATE and CHANNELS are required";
            return l;
        }
        h.imu.rate_hz = h.plate.rate_hz;
    }
    if (std::string e = checkSets(h); !e.empty()) {
        l.error = "header: " + e;
        return l;
    }
    l.kind = Line::Header;
    return l;
}

}  // namespace

bool Header::hasLoadCells() const {
    for (const Stream* s : {&plate, &imu})
        for (const Channel& c : s->channels)
            if (c.name == "tl") return true;
    return false;
}
bool Header::hasSixAxis() const {
    for (const Stream* s : {&plate, &imu})
        for (const Channel& c : s->channels)
            if (c.name == "fz") return true;
    return false;
}
bool Header::hasImu() const {
    for (const Stream* s : {&plate, &imu})
        for (const Channel& c : s->channels)
            if (c.name == "acc_ap") return true;
    return false;
}

std::string checksum(std::string_view payload) {
    unsigned x = 0;
    for (char c : payload) x ^= static_cast<unsigned char>(c);
    const char* hex = "0123456789ABCDEF";
    return {hex[(x >> 4) & 15], hex[x & 15]};
}

Line parseLine(std::string_view line) {
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
    Line l;
    if (line.size() + 1 > kMaxLineBytes) {
        l.error = "line longer than " + std::to_string(kMaxLineBytes) + " bytes";
        return l;
    }
    // The checksum: "*hh" at the end (every v2 line; v1 data lines).
    const auto star = line.rfind('*');
    const bool hasSum = star != std::string_view::npos && star + 3 == line.size();
    std::string_view payload = hasSum ? line.substr(0, star) : line;
    if (hasSum) {
        std::string got = str(line.substr(star + 1));
        for (char& c : got) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        if (got != checksum(payload)) {
            l.kind = Line::BadChecksum;
            l.error = "checksum " + got + " where the line's is " + checksum(payload);
            return l;
        }
    }
    if (payload.substr(0, 9) == "#SWAYLAB,") return headerLine(payload, hasSum);
    if (!hasSum) {
        l.error = "data line without *hh checksum";
        return l;
    }
    std::size_t at = 0;
    if (!payload.empty() && (payload[0] == 'P' || payload[0] == 'I')) {
        l.stream = payload[0];
        at = 1;
    }
    const auto fields = split(payload.substr(at), ',');
    if (fields.size() < 2) {
        l.error = "data line with no values";
        return l;
    }
    const std::string_view s = fields[0];
    std::uint64_t seq = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), seq);
    if (s.empty() || s.size() > 10 || r.ec != std::errc() || r.ptr != s.data() + s.size() ||
        seq > 0xFFFFFFFFull) {
        l.error = "sequence number '" + str(s) + "' is not an integer in 0 to 4294967295";
        return l;
    }
    l.seq = static_cast<std::uint32_t>(seq);
    for (std::size_t i = 1; i < fields.size(); ++i) {
        const auto v = number(fields[i]);
        if (!v) {
            l.error = "value " + std::to_string(i) + " ('" + str(fields[i]) + "') is not a number";
            l.values.clear();
            return l;
        }
        l.values.push_back(*v);
    }
    l.kind = Line::Data;
    return l;
}

void Decoder::fail(std::string why) {
    fatal_ = std::move(why);
    detail_ = fatal_;
}

Decoder::Event Decoder::feed(std::string_view text) {
    if (!fatal_.empty()) return Event::Fatal;
    ++counters_.lines;
    const Line l = parseLine(text);
    switch (l.kind) {
        case Line::BadHeader:
            fail(counters_.samples() > 0
                     ? "while recording, the device sent a header the host refuses: " + l.error
                     : l.error);
            return Event::Fatal;
        case Line::Header:
            if (header_ && header_->text != l.header.text) {
                if (counters_.samples() > 0) {
                    fail("the device changed its header while recording (was: " + header_->text +
                         "; now: " + l.header.text + ")");
                    return Event::Fatal;
                }
                plate_ = imu_ = {};
            }
            header_ = l.header;
            detail_.clear();
            return Event::Header;
        case Line::BadChecksum:
            ++counters_.checksum;
            detail_ = l.error;
            return Event::Checksum;
        case Line::Garbage:
            ++counters_.garbage;
            detail_ = l.error;
            return Event::Garbage;
        case Line::Data:
            break;
    }
    if (!header_) {
        ++counters_.before_header;
        return Event::BeforeHeader;
    }
    const Header& h = *header_;
    const char stream = h.one_stream ? 0 : l.stream;
    if (h.one_stream ? l.stream != 0 : (l.stream != 'P' && l.stream != 'I')) {
        ++counters_.garbage;
        detail_ = h.one_stream ? "a version-2 data line from a version-1 device"
                               : "a data line without its stream letter (P or I)";
        return Event::Garbage;
    }
    const Stream& s = stream == 'I' ? h.imu : h.plate;
    if (!s.present()) {
        ++counters_.garbage;
        detail_ = std::string("an ") + l.stream + " line, but the header declares no such stream";
        return Event::Garbage;
    }
    if (l.values.size() != s.channels.size()) {
        ++counters_.garbage;
        detail_ = std::to_string(l.values.size()) + " values where the header declares " +
                  std::to_string(s.channels.size());
        return Event::Garbage;
    }
    // The sequence number (§4): Δ modulo 2³².
    StreamState& st = stream == 'I' ? imu_ : plate_;
    const std::string letter = stream ? std::string(1, stream) : std::string("P");
    Event ev = Event::Sample;
    std::uint64_t index = 0;
    if (!st.started) {
        // Version 2 counts from 0 at S: a first sample k > 0 means k lost at the start.
        index = h.version == 2 ? l.seq : 0;
        if (index > 0) {
            ++counters_.gaps;
            counters_.lost += index;
            if (gapSpans_.size() < kMaxFlagSpans)
                gapSpans_.push_back(letter + ":0-" + std::to_string(static_cast<double>(index) / s.rate_hz));
            detail_ =
                std::to_string(index) + " sample(s) lost before " + letter + "#" + std::to_string(l.seq);
            ev = Event::Gap;
        }
    } else {
        const std::uint32_t delta = l.seq - st.last;  // modulo 2³²
        if (delta == 0) {
            ++counters_.duplicate;
            detail_ = letter + "#" + std::to_string(l.seq) + " came twice";
            return Event::Duplicate;
        }
        if (delta > 0x80000000u) {
            ++counters_.late;
            detail_ = letter + "#" + std::to_string(l.seq) + " came after #" + std::to_string(st.last);
            return Event::Late;
        }
        index = st.index + delta;
        if (delta > 1) {
            ++counters_.gaps;
            counters_.lost += delta - 1;
            if (gapSpans_.size() < kMaxFlagSpans)
                gapSpans_.push_back(letter + ":" +
                                    std::to_string(static_cast<double>(st.index + 1) / s.rate_hz) + "-" +
                                    std::to_string(static_cast<double>(index) / s.rate_hz));
            detail_ =
                std::to_string(delta - 1) + " sample(s) lost before " + letter + "#" + std::to_string(l.seq);
            ev = Event::Gap;
        }
    }
    st.started = true;
    st.last = l.seq;
    st.index = index;
    const double t = static_cast<double>(index) / s.rate_hz;
    lastTime_ = std::max(lastTime_.value_or(t), t);
    layout(block_);
    Recording& b = block_;
    auto value = [&](const char* name) -> std::optional<double> {
        for (std::size_t i = 0; i < s.channels.size(); ++i)
            if (s.channels[i].name == name) return l.values[i] * s.channels[i].to_si;
        return std::nullopt;
    };
    if (stream != 'I') {
        b.time.push_back(t);
        ++counters_.plate_samples;
        if (h.hasLoadCells()) {
            LoadCells& c = *b.load_cells;
            c.tl.push_back(*value("tl"));
            c.tr.push_back(*value("tr"));
            c.bl.push_back(*value("bl"));
            c.br.push_back(*value("br"));
        } else if (h.hasSixAxis()) {
            SixAxis& p = b.plates.front();
            p.fx.push_back(*value("fx"));
            p.fy.push_back(*value("fy"));
            p.fz.push_back(*value("fz"));
            p.mx.push_back(*value("mx"));
            p.my.push_back(*value("my"));
            p.mz.push_back(value("mz").value_or(0.0));
        }
    }
    if (h.hasImu() && (stream == 'I' || h.one_stream)) {
        ImuData& m = *b.imu;
        m.time.push_back(t);
        ++counters_.imu_samples;
        m.acc_ap.push_back(*value("acc_ap"));
        m.acc_ml.push_back(*value("acc_ml"));
        m.acc_v.push_back(*value("acc_v"));
        if (value("gyro_ap")) {
            m.gyro_ap.push_back(*value("gyro_ap"));
            m.gyro_ml.push_back(*value("gyro_ml"));
            m.gyro_v.push_back(*value("gyro_v"));
        }
    }
    return ev;
}

void Decoder::layout(Recording& b) const {
    const Header& h = *header_;
    if (b.fs > 0 || b.imu || b.load_cells || !b.plates.empty()) return;
    b.fs = h.hasPlate() ? h.plate.rate_hz : 0.0;
    if (h.hasLoadCells()) {
        b.load_cells = LoadCells{};
        if (h.cells_ap_m) b.load_cells->length_ap = *h.cells_ap_m;
        if (h.cells_ml_m) b.load_cells->width_ml = *h.cells_ml_m;
    }
    if (h.hasSixAxis()) {
        b.plates.resize(1);
        PlateGeometry g;
        g.surface_from_origin_down = -h.depth_m.value_or(0.0);  // z down: the surface is above the origin
        if (h.size_ap_m) g.length_ap = *h.size_ap_m;
        if (h.size_ml_m) g.width_ml = *h.size_ml_m;
        b.geometry = {g};
    }
    if (h.hasImu()) {
        b.imu = ImuData{};
        b.imu->fs = h.one_stream ? h.plate.rate_hz : h.imu.rate_hz;
    }
}

std::map<std::string, std::string> Decoder::metadata() const {
    std::map<std::string, std::string> m;
    if (header_) {
        const Header& h = *header_;
        m["device.protocol"] = "SwayLab serial " + std::to_string(h.version);
        m["device.header"] = h.text;
        if (!h.device.empty()) m["device.name"] = h.device;
        for (const Stream* s : {&h.plate, &h.imu})
            for (const Channel& c : s->channels) {
                m["channel." + c.name + ".unit_sent"] = c.unit.empty() ? "(SI)" : c.unit;
                if (c.resolution > 0) m["channel." + c.name + ".resolution"] = std::to_string(c.resolution);
            }
        if (h.imu_height_m) m["imu.height_m"] = std::to_string(*h.imu_height_m);
        if (h.hasLoadCells())
            m["load_cells.geometry"] =
                h.cells_ap_m ? "from the device's header" : "Wii Balance Board (default)";
        if (h.hasSixAxis())
            m["plate.geometry"] =
                h.depth_m ? "from the device's header" : "transducer at the surface (default)";
    }
    m[link_key::kLost] = std::to_string(counters_.lost);
    m[link_key::kGaps] = std::to_string(counters_.gaps);
    m[link_key::kChecksum] = std::to_string(counters_.checksum);
    m[link_key::kGarbage] = std::to_string(counters_.garbage);
    m[link_key::kLate] = std::to_string(counters_.late);
    m[link_key::kDuplicate] = std::to_string(counters_.duplicate);
    std::string spans;
    for (const auto& g : gapSpans_) spans += (spans.empty() ? "" : ";") + g;
    if (!spans.empty()) m[link_key::kGapSpans] = spans;
    return m;
}

Recording Decoder::takeBlock() {
    Recording b = std::move(block_);
    block_ = Recording{};
    if (header_) layout(b);  // also without samples: the metadata's block has the trial's layout
    b.metadata = metadata();
    return b;
}

}  // namespace swaylab::serial
