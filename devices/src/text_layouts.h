#pragma once
// What the columns of a delimited text mean: header cells, the generic roles and their units, and
// the named layouts recognised by their header (BDS, PDS). Parsing the rows is text_reader.cpp's.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "swaylab/core/types.h"

namespace swaylab::text {

std::string lower(std::string s);
/// s without surrounding blanks and quotes.
std::string trim(std::string_view s);
/// A number as written in a cell ("−7.988789", "1e-3", "+2", "NaN", "inf"; empty or out of range:
/// NaN); nullopt for anything else. Shared by the delimited-text and phone-export readers.
std::optional<double> parseNumber(std::string_view cell);

/// One header cell: "COPx[cm]" is raw "COPx[cm]", name "copx", unit "cm"; "Accel_X (m/s^2)" is
/// name "accel_x", unit "m/s^2".
struct Header {
    std::string raw;   // as written
    std::string name;  // without unit, lower case
    std::string unit;  // as written inside [] or (), may be empty
};
Header parseHeader(std::string_view cell);

/// The generic layout's roles (the swaylab-cli contract) and the header names that mean them.
const std::vector<std::pair<std::string, std::vector<std::string>>>& roleAliases();
/// The quantity of a role: 't' time, 'F' force, 'M' moment, 'L' length, 'A' acceleration,
/// 'G' angular rate.
char roleKind(const std::string& role);
/// The factor from `unit` to SI for a quantity kind; nullopt when the unit does not fit it.
std::optional<double> unitFactor(char kind, std::string unit);
/// The units unitFactor knows for a kind, for messages ("N|kN|lbf").
const char* expectedUnits(char kind);

/// The PDS layout as published (dos Santos, Fukuchi, Fukuchi & Duarte 2017, PeerJ 5:e3626; the
/// files of its Figshare data set, e.g. PDS13OR2grf.txt): a header without units,
/// `Time RGRF_X RGRF_Y RGRF_Z LGRF_X LGRF_Y LGRF_Z GRFNET_X GRFNET_Y GRFNET_Z RCOP_X RCOP_Y RCOP_Z
/// LCOP_X LCOP_Y LCOP_Z COPNET_X COPNET_Y COPNET_Z RFREEMOMENT_Y LFREEMOMENT_Y`: a lab frame with
/// X = ap (anterior +), Y = up, Z = ml (right +); ground *reaction* forces on the subject [N] of the
/// right (R) and left (L) plate and of both (NET); COP [m]; free moments about Y [N·m].
struct PdsLayout {
    bool present = false;
    std::vector<bool> taken;  // per column: read by the layout (the others are the generic roles')
};
PdsLayout recognisePds(const std::vector<Header>& headers);
/// The right and left plates (forces applied by the subject in the internal plate frame, moments
/// about the lab origin chosen so that the six-axis COP formula gives back each plate's COP and
/// free moment), the net COP as the recording's COP (the one the authors analysed), and the net
/// force and the vertical COP coordinates (zero: the plate surface) as extra channels.
void applyPds(const std::vector<Header>& headers, std::vector<Series>& cols, Recording& r);

/// The name of a recognised layout for the trial's metadata ("bds", "pds"), or empty.
std::string layoutName(const std::vector<Header>& headers, bool pds);

}  // namespace swaylab::text
