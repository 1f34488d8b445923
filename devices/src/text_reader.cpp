// Delimited text (CSV, TSV, space-separated) with one header row: the rows are parsed here; what the
// columns mean (roles, units, the BDS and PDS layouts) is text_layouts.cpp's.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include "swaylab/devices/clock.h"
#include "swaylab/devices/reader.h"
#include "text_layouts.h"

namespace swaylab {
namespace {

using text::Header;
using text::parseNumber;

constexpr std::size_t kMaxLineBytes = std::size_t{1} << 16;  // a row or the header
constexpr std::size_t kMaxColumns = 4096;

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '"' || c == '\'';
}
std::string_view trimView(std::string_view f) {
    while (!f.empty() && isBlank(f.front())) f.remove_prefix(1);
    while (!f.empty() && isBlank(f.back())) f.remove_suffix(1);
    return f;
}

// The fields of a line: split at `delim`, or at runs of blanks when `whitespace`.
void splitLine(std::string_view line, char delim, bool whitespace, std::vector<std::string_view>& out) {
    out.clear();
    if (whitespace) {
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            if (i == line.size()) break;
            std::size_t j = i;
            while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
            out.push_back(line.substr(i, j - i));
            i = j;
        }
        return;
    }
    for (std::size_t i = 0;;) {
        const std::size_t j = line.find(delim, i);
        out.push_back(line.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i));
        if (j == std::string_view::npos) break;
        i = j + 1;
    }
}

class Parser {
  public:
    Parser(std::string name, const ReadOptions& opt) : name_(std::move(name)), opt_(opt) {}

    Recording parse(std::string_view text) {
        if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
        std::size_t pos = 0;
        std::string_view line;
        while (nextLine(text, pos, line)) {
            const std::string_view t = trimView(line);
            if (t.empty() || t[0] == '#') continue;
            if (!haveHeader_) {
                header(line);
                continue;
            }
            row(line);
        }
        return finish();
    }

  private:
    std::string where(std::size_t line) const { return "line " + std::to_string(line); }
    std::string where(std::size_t line, std::size_t c) const {
        return where(line) + ", column '" + headers_[c].raw + "'";
    }

    bool nextLine(std::string_view text, std::size_t& pos, std::string_view& line) {
        if (pos >= text.size()) return false;
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string_view::npos) nl = text.size();
        if (nl - pos > kMaxLineBytes)
            throw ReadError(name_, where(lineNo_ + 1),
                            "line longer than " + std::to_string(kMaxLineBytes) +
                                " bytes: expected rows of a delimited text");
        line = text.substr(pos, nl - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos = nl + 1;
        ++lineNo_;
        return true;
    }

    // The header row: delimiter, layout, roles and unit factors.
    void header(std::string_view line) {
        haveHeader_ = true;
        headerLine_ = lineNo_;
        // Delimiter: tab, semicolon, comma, else runs of spaces.
        if (line.find('\t') != std::string_view::npos)
            delim_ = '\t';
        else if (line.find(';') != std::string_view::npos)
            delim_ = ';';
        else if (line.find(',') != std::string_view::npos)
            delim_ = ',';
        else
            ws_ = true;
        splitLine(line, delim_, ws_, fields_);
        for (std::string_view c : fields_) headers_.push_back(text::parseHeader(c));
        ncol_ = headers_.size();
        if (ncol_ < 2)
            throw ReadError(name_, where(headerLine_), "expected at least two columns in the header");
        if (ncol_ > kMaxColumns)
            throw ReadError(
                name_, where(headerLine_),
                std::to_string(ncol_) + " columns: expected at most " + std::to_string(kMaxColumns));
        pds_ = text::recognisePds(headers_);

        // Roles: --column overrides, then aliases (the first column of a role wins).
        roleOf_.assign(ncol_, std::string());
        for (const auto& [role, header] : opt_.columns) {
            const auto& aliases = text::roleAliases();
            const std::string& wanted = role;  // clang 14 cannot capture a structured binding
            if (std::none_of(aliases.begin(), aliases.end(),
                             [&](const auto& a) { return a.first == wanted; }))
                throw ReadError(name_, "",
                                "--column " + role + "=...: unknown role '" + role +
                                    "' (expected time, fx..mz, cop_ap, cop_ml, acc_*, gyro_*)");
            bool found = false;
            for (std::size_t c = 0; c < ncol_; ++c)
                if (text::lower(headers_[c].raw) == text::lower(header) ||
                    headers_[c].name == text::lower(header)) {
                    roleOf_[c] = role;
                    pds_.taken[c] = false;
                    found = true;
                }
            if (!found)
                throw ReadError(name_, where(headerLine_),
                                "--column " + role + "=" + header + ": no such column");
        }
        for (std::size_t c = 0; c < ncol_; ++c) {
            if (!roleOf_[c].empty() || pds_.taken[c]) continue;
            for (const auto& [role, names] : text::roleAliases()) {
                if (std::find(names.begin(), names.end(), headers_[c].name) == names.end()) continue;
                if (std::find(roleOf_.begin(), roleOf_.end(), role) != roleOf_.end()) continue;
                if (opt_.columns.count(role) == 0) roleOf_[c] = role;
            }
        }
        factor_.assign(ncol_, 1.0);
        for (std::size_t c = 0; c < ncol_; ++c) {
            if (roleOf_[c].empty()) continue;
            const char kind = text::roleKind(roleOf_[c]);
            std::string u = headers_[c].unit;
            if (auto it = opt_.units.find(roleOf_[c]); it != opt_.units.end()) u = it->second;
            const auto f = text::unitFactor(kind, u);
            if (!f)
                throw ReadError(name_, where(headerLine_, c),
                                "unit '" + u + "' does not fit " + roleOf_[c] + ": expected " +
                                    text::expectedUnits(kind));
            factor_[c] = *f;
        }
        cols_.assign(ncol_, Series());
    }

    void row(std::string_view line) {
        splitLine(line, delim_, ws_, fields_);
        if (!ws_ && fields_.size() == ncol_ + 1 && trimView(fields_.back()).empty())
            fields_.pop_back();  // a trailing delimiter
        if (fields_.size() != ncol_)
            throw ReadError(name_, where(lineNo_),
                            "expected " + std::to_string(ncol_) + " fields as in the header, found " +
                                std::to_string(fields_.size()));
        if (!decided_) {
            // A decimal comma is possible only when the delimiter is not a comma.
            decimalComma_ =
                delim_ != ',' && std::any_of(fields_.begin(), fields_.end(), [](std::string_view f) {
                    return f.find(',') != std::string_view::npos && f.find('.') == std::string_view::npos;
                });
            decided_ = true;
        }
        for (std::size_t c = 0; c < ncol_; ++c) {
            std::string_view f = trimView(fields_[c]);
            if (decimalComma_) {
                cell_.assign(f);
                std::replace(cell_.begin(), cell_.end(), ',', '.');
                f = cell_;
            }
            const std::optional<double> v = parseNumber(f);
            if (!v)
                throw ReadError(name_, where(lineNo_, c),
                                "expected a number, found '" + printable(f.substr(0, 40)) + "'");
            cols_[c].push_back(*v * factor_[c]);
        }
    }

    // Control bytes of a file are never echoed raw.
    static std::string printable(std::string_view s) {
        std::string out;
        for (unsigned char ch : s) out += ch < 0x20 || ch == 0x7f ? '?' : static_cast<char>(ch);
        return out;
    }

    Series* col(const std::string& role) {
        for (std::size_t c = 0; c < ncol_; ++c)
            if (roleOf_[c] == role) return &cols_[c];
        return nullptr;
    }

    // The median interval of the time stamps; 0 when they do not increase.
    static double rateFromTimes(const Series& t) {
        Series d;
        for (std::size_t i = 1; i < t.size(); ++i)
            if (std::isfinite(t[i] - t[i - 1])) d.push_back(t[i] - t[i - 1]);
        if (d.empty()) return 0.0;
        std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
        const double med = d[d.size() / 2];
        return med > 0 ? 1.0 / med : 0.0;
    }

    double sampleRate(std::size_t n, Recording& r) {
        double fs = opt_.rate_hz.value_or(0.0);
        const bool hasTime = col("time") != nullptr;
        if (hasTime) {
            r.time = std::move(*col("time"));
            if (!(fs > 0)) fs = rateFromTimes(r.time);
        }
        if (!(fs > 0)) {
            if (hasTime && n == 1)
                throw ReadError(name_, where(headerLine_ + 1),
                                "a single data row: one time stamp gives no sample rate; give --rate HZ");
            throw ReadError(name_, where(headerLine_),
                            hasTime ? "the time stamps do not increase: no sample rate; give --rate HZ"
                                    : "cannot tell the sample rate: no time column; give --rate HZ");
        }
        // Round rates within 0.01 % of an integer (time columns printed with few decimals).
        if (std::abs(fs - std::round(fs)) < 1e-4 * fs) fs = std::round(fs);
        return fs;
    }

    Recording finish() {
        if (!haveHeader_)
            throw ReadError(name_, "line 1",
                            "no header row: expected column names such as Time[s] Fx[N] ...");
        const std::size_t n = cols_.front().size();
        if (n == 0) throw ReadError(name_, where(headerLine_ + 1), "no data rows after the header");
        Recording r;
        r.metadata["source.format"] = "text";
        r.metadata["source.file"] = name_;
        const double fs = sampleRate(n, r);
        // A time column in Unix time (a logger's wall-clock stamps): kept relative to the first
        // stamp, and that stamp kept as the clock's zero for an IMU recorded apart (clock.h).
        if (!r.time.empty() && looksUnixTime(r.time.front())) {
            const double t0 = r.time.front();
            for (double& t : r.time) t -= t0;
            setClockEpoch(r, t0);
        }
        if (pds_.present) text::applyPds(headers_, cols_, r);
        const bool hasForces = col("fz") != nullptr;
        if (hasForces) {
            SixAxis s;
            auto take = [&](const char* role) { return col(role) ? std::move(*col(role)) : Series(n, 0.0); };
            if (!col("mx") || !col("my"))
                if (!col("cop_ap") || !col("cop_ml"))
                    throw ReadError(
                        name_, where(headerLine_),
                        "forces without Mx and My and without COP columns: the COP cannot be computed");
            s.fx = take("fx");
            s.fy = take("fy");
            s.fz = take("fz");
            s.mx = take("mx");
            s.my = take("my");
            s.mz = take("mz");
            r.plates.push_back(std::move(s));
            r.geometry.push_back(PlateGeometry{});
            r.metadata["plate.convention"] =
                "as read: x = ap, y = ml (right), z = down, force applied by the subject (BDS/AMTI layout)";
        }
        if (col("cop_ap") && col("cop_ml")) {
            r.cop_ap = std::move(*col("cop_ap"));
            r.cop_ml = std::move(*col("cop_ml"));
        } else if (!hasForces && (col("cop_ap") || col("cop_ml"))) {
            throw ReadError(name_, where(headerLine_), "only one COP axis: expected both cop_ap and cop_ml");
        }
        if (!r.plates.empty() || !r.cop_ap.empty()) r.fs = fs;
        if (col("acc_ap") && col("acc_ml") && col("acc_v")) {
            ImuData imu;
            imu.fs = fs;
            imu.time = r.time;
            imu.acc_ap = std::move(*col("acc_ap"));
            imu.acc_ml = std::move(*col("acc_ml"));
            imu.acc_v = std::move(*col("acc_v"));
            if (col("gyro_ap") && col("gyro_ml")) {
                imu.gyro_ap = std::move(*col("gyro_ap"));
                imu.gyro_ml = std::move(*col("gyro_ml"));
                imu.gyro_v = col("gyro_v") ? std::move(*col("gyro_v")) : Series(n, 0.0);
            }
            r.imu = std::move(imu);
        }
        if (r.plates.empty() && r.cop_ap.empty() && !r.imu)
            throw ReadError(
                name_, where(headerLine_),
                "no force-plate, COP or IMU columns recognised: expected Fx..Mz, COP_ap/COP_ml or "
                "acc_ap/acc_ml/acc_v (or map them with --column ROLE=HEADER)");
        for (std::size_t c = 0; c < ncol_; ++c)
            if (roleOf_[c].empty() && !pds_.taken[c])
                r.extra.push_back({headers_[c].raw, headers_[c].unit, std::move(cols_[c])});
        if (const std::string layout = text::layoutName(headers_, pds_.present); !layout.empty())
            r.metadata["source.layout"] = layout;
        return r;
    }

    const std::string name_;
    const ReadOptions& opt_;
    std::size_t lineNo_ = 0, headerLine_ = 0, ncol_ = 0;
    bool haveHeader_ = false, ws_ = false, decided_ = false, decimalComma_ = false;
    char delim_ = ' ';
    std::vector<Header> headers_;
    text::PdsLayout pds_;
    std::vector<std::string> roleOf_;
    std::vector<double> factor_;
    std::vector<Series> cols_;
    std::vector<std::string_view> fields_;
    std::string cell_;
};

}  // namespace

Recording parseDelimitedText(std::string_view text, const std::string& name, const ReadOptions& opt) {
    return Parser(name, opt).parse(text);
}

Recording readDelimitedText(const std::string& path, const ReadOptions& opt) {
    return parseDelimitedText(readFileBytes(path, opt.max_bytes), path, opt);
}

}  // namespace swaylab
