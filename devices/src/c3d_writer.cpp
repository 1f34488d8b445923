#include "swaylab/devices/c3d_writer.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace swaylab {
namespace {

void put16(std::string& b, std::size_t off, std::int16_t v) {
    b[off] = static_cast<char>(v & 0xff);
    b[off + 1] = static_cast<char>((v >> 8) & 0xff);
}
void putf(std::string& b, std::size_t off, float v) {
    std::memcpy(&b[off], &v, 4);
}
void app16(std::string& b, std::int16_t v) {
    b.push_back(static_cast<char>(v & 0xff));
    b.push_back(static_cast<char>((v >> 8) & 0xff));
}
void appf(std::string& b, float v) {
    char c[4];
    std::memcpy(c, &v, 4);
    b.append(c, 4);
}

class Params {
  public:
    void group(int id, const std::string& name) {
        s_.push_back(static_cast<char>(name.size()));
        s_.push_back(static_cast<char>(-id));
        s_ += name;
        app16(s_, 3);  // offset to the next entry: this field (2) + description length byte (1)
        s_.push_back(0);
    }
    void ints(int g, const std::string& name, const std::vector<int>& dims,
              const std::vector<std::int16_t>& v) {
        std::string d;
        for (auto x : v) app16(d, x);
        entry(g, name, 2, dims, d);
    }
    void floats(int g, const std::string& name, const std::vector<int>& dims, const std::vector<float>& v) {
        std::string d;
        for (auto x : v) appf(d, x);
        entry(g, name, 4, dims, d);
    }
    void chars(int g, const std::string& name, const std::vector<std::string>& v, int width) {
        std::string d;
        for (const auto& x : v)
            d += x.substr(0, static_cast<std::size_t>(width)) +
                 std::string(static_cast<std::size_t>(width) -
                                 std::min<std::size_t>(x.size(), static_cast<std::size_t>(width)),
                             ' ');
        entry(g, name, -1,
              v.size() == 1 ? std::vector<int>{width} : std::vector<int>{width, static_cast<int>(v.size())},
              d);
    }
    std::string finish() {
        // The last entry's offset is 0.
        if (lastOffsetPos_) put16(s_, lastOffsetPos_, 0);
        return s_;
    }

  private:
    void entry(int g, const std::string& name, int type, const std::vector<int>& dims,
               const std::string& data) {
        s_.push_back(static_cast<char>(name.size()));
        s_.push_back(static_cast<char>(g));
        s_ += name;
        const std::size_t offPos = s_.size();
        app16(s_, 0);
        s_.push_back(static_cast<char>(type));
        s_.push_back(static_cast<char>(dims.size()));
        for (int d : dims) s_.push_back(static_cast<char>(d));
        s_ += data;
        s_.push_back(0);  // no description
        put16(s_, offPos, static_cast<std::int16_t>(s_.size() - offPos));
        lastOffsetPos_ = offPos;
    }
    std::string s_;
    std::size_t lastOffsetPos_ = 0;
};

}  // namespace

std::string writeC3d(const C3dWriteSpec& w) {
    const std::size_t nc = w.analog.size();
    if (nc == 0 || w.labels.size() != nc)
        throw std::invalid_argument("C3D writer: one label per analog channel");
    const std::size_t n = w.analog.front().size();
    for (const auto& c : w.analog)
        if (c.size() != n) throw std::invalid_argument("C3D writer: analog channels differ in length");
    const std::size_t spf = static_cast<std::size_t>(w.analog_per_frame);
    if (spf == 0 || n % spf != 0)
        throw std::invalid_argument("C3D writer: samples must be a multiple of analog_per_frame");
    const std::size_t frames = n / spf;
    if (frames > 65535) throw std::invalid_argument("C3D writer: more than 65535 frames");
    Params p;
    p.group(1, "POINT");
    p.ints(1, "USED", {}, {0});
    p.floats(1, "RATE", {}, {static_cast<float>(w.point_rate_hz)});
    p.ints(1, "FRAMES", {}, {static_cast<std::int16_t>(static_cast<std::uint16_t>(frames))});
    p.floats(1, "SCALE", {}, {-1.0f});
    p.chars(1, "UNITS", {"mm"}, 2);
    p.group(2, "ANALOG");
    p.ints(2, "USED", {}, {static_cast<std::int16_t>(nc)});
    p.chars(2, "LABELS", w.labels, 8);
    std::vector<std::string> units = w.units;
    units.resize(nc, "V");
    p.chars(2, "UNITS", units, 4);
    p.floats(2, "SCALE", {static_cast<int>(nc)}, std::vector<float>(nc, 1.0f));
    p.ints(2, "OFFSET", {static_cast<int>(nc)}, std::vector<std::int16_t>(nc, 0));
    p.floats(2, "GEN_SCALE", {}, {1.0f});
    p.floats(2, "RATE", {}, {static_cast<float>(w.point_rate_hz * static_cast<double>(spf))});
    p.group(3, "FORCE_PLATFORM");
    const auto np = static_cast<int>(w.plates.size());
    p.ints(3, "USED", {}, {static_cast<std::int16_t>(np)});
    if (np > 0) {
        std::vector<std::int16_t> type, chan;
        std::vector<float> corners, origin;
        for (const auto& pl : w.plates) {
            type.push_back(static_cast<std::int16_t>(pl.type));
            for (int c : pl.channel) chan.push_back(static_cast<std::int16_t>(c));
            for (const auto& c : pl.corners)
                for (double v : c) corners.push_back(static_cast<float>(v));
            for (double v : pl.origin) origin.push_back(static_cast<float>(v));
        }
        p.ints(3, "TYPE", {np}, type);
        p.ints(3, "CHANNEL", {6, np}, chan);
        p.floats(3, "CORNERS", {3, 4, np}, corners);
        p.floats(3, "ORIGIN", {3, np}, origin);
        p.ints(3, "ZERO", {2}, {1, 0});
    }
    std::vector<std::string> groups = {"POINT", "ANALOG", "FORCE_PLATFORM"};  // ids 1, 2, 3
    for (const auto& x : w.extra) {
        std::size_t g = 0;
        while (g < groups.size() && groups[g] != x.group) ++g;
        if (g == groups.size()) {
            groups.push_back(x.group);
            p.group(static_cast<int>(g + 1), x.group);
        }
        std::size_t count = 1;
        for (int d : x.dims) count *= static_cast<std::size_t>(d);
        if (count != x.values.size())
            throw std::invalid_argument("C3D writer: " + x.group + ":" + x.name + " has " +
                                        std::to_string(x.values.size()) + " values for its dimensions");
        p.floats(static_cast<int>(g + 1), x.name, x.dims, x.values);
    }
    const std::string params = p.finish();
    const std::size_t paramBlocks = (params.size() + 4 + 511) / 512;
    std::string out(512, '\0');
    out[0] = 2;
    out[1] = 0x50;
    put16(out, 2, 0);
    put16(out, 4, static_cast<std::int16_t>(nc * spf));
    put16(out, 6, 1);
    put16(out, 8, static_cast<std::int16_t>(static_cast<std::uint16_t>(frames)));
    put16(out, 10, 0);
    putf(out, 12, -1.0f);
    put16(out, 16, static_cast<std::int16_t>(2 + paramBlocks));
    put16(out, 18, static_cast<std::int16_t>(spf));
    putf(out, 20, static_cast<float>(w.point_rate_hz));
    std::string ps(paramBlocks * 512, '\0');
    ps[0] = 1;
    ps[1] = 0x50;
    ps[2] = static_cast<char>(paramBlocks);
    ps[3] = 84;  // Intel
    std::memcpy(&ps[4], params.data(), params.size());
    out += ps;
    std::string data;
    data.reserve(n * nc * 4);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t c = 0; c < nc; ++c) appf(data, static_cast<float>(w.analog[c][i]));
    out += data;
    out.resize((out.size() + 511) / 512 * 512, '\0');
    return out;
}

}  // namespace swaylab
