// particle_sources.cpp: see particle_sources.h.
#include "model/particle_sources.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/range.h"
#include "core/input_file.h"
#include "core/error.h"
#include "core/rng.h"
#include "model/point_hash.h"

namespace rheo {

namespace {

// Fields separated by commas, blanks, tabs or semicolons; a field in double quotes (RFC 4180,
// as rheodem writes a name with a comma) keeps its separators, "" inside it is one quote.
std::vector<std::string> split_fields(const std::string& line, const std::string& where) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false, was_quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
        const char ch = line[k];
        if (quoted) {
            if (ch != '"') {
                cur.push_back(ch);
            } else if (k + 1 < line.size() && line[k + 1] == '"') {
                cur.push_back('"');
                ++k;
            } else {
                quoted = false;
            }
        } else if (ch == '"' && cur.empty() && !was_quoted) {
            quoted = was_quoted = true;
        } else if (ch == ',' || ch == ' ' || ch == '\t' || ch == ';' || ch == '\r') {
            if (!cur.empty() || was_quoted) out.push_back(cur);
            cur.clear();
            was_quoted = false;
        } else if (was_quoted) {
            throw InputError(fmt::format("{}: text after the closing double quote of a field (a quote inside "
                                         "a quoted field is written twice)", where));
        } else {
            cur.push_back(ch);
        }
    }
    if (quoted)
        throw InputError(fmt::format("{}: a quoted field has no closing double quote", where));
    if (!cur.empty() || was_quoted) out.push_back(cur);
    return out;
}

// The counts of a bed sidecar, if `csv_path` has one ("format": "rheodem bed"); a JSON file of
// that name that is not a bed sidecar is no business of the reader.
std::optional<std::pair<std::int64_t, std::int64_t>> sidecar_counts(const std::string& csv_path) {
    const std::string side = bed_sidecar_path(csv_path);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(side, ec)) return std::nullopt;
    const std::optional<std::string> text = read_whole_file(side);
    if (!text) return std::nullopt;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(*text);
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;
    }
    if (!j.is_object() || j.value("format", "") != kBedFormat) return std::nullopt;
    auto count = [&](const char* k) {
        if (!j.contains(k) || !j[k].is_number_integer() || j[k].get<std::int64_t>() < 0)
            throw InputError(fmt::format("{}: the bed sidecar's \"{}\" must be an integer >= 0 (the {} of {}); "
                                         "write the bed again", side, k, k, csv_path));
        return j[k].get<std::int64_t>();
    };
    return std::pair{count("spheres"), count("clumps")};
}

bool parse_double(const std::string& s, double& v) {
    // Decimal notation only: strtod would also take hexadecimal ("0x10" = 16), "inf" and "nan".
    if (s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && !s.empty();  // the whole field (an embedded NUL is not)
}

// ---- particle files

enum class Quantity { id, length, velocity, spin, unitless, text };

struct ColumnKind {
    const char* name;
    Quantity quantity;
    bool clump;  // only with a 'shape' column
};

constexpr ColumnKind kColumns[] = {
    {"id", Quantity::id, false},         {"x", Quantity::length, false},       {"y", Quantity::length, false},
    {"z", Quantity::length, false},      {"radius", Quantity::length, false},  {"diameter", Quantity::length, false},
    {"material", Quantity::text, false}, {"vx", Quantity::velocity, false},    {"vy", Quantity::velocity, false},
    {"vz", Quantity::velocity, false},   {"wx", Quantity::spin, false},        {"wy", Quantity::spin, false},
    {"wz", Quantity::spin, false},       {"shape", Quantity::text, false},     {"shape_diameter", Quantity::length, true},
    {"qw", Quantity::unitless, true},    {"qx", Quantity::unitless, true},     {"qy", Quantity::unitless, true},
    {"qz", Quantity::unitless, true},    {"lx", Quantity::unitless, true},     {"ly", Quantity::unitless, true},
    {"lz", Quantity::unitless, true},
};

struct Unit {
    const char* name;
    double factor;  // to SI
};

std::vector<Unit> units_of(Quantity q) {
    switch (q) {
        case Quantity::length: return {{"m", 1.0}, {"mm", 1e-3}, {"um", 1e-6}, {"\xc2\xb5m", 1e-6}, {"\xce\xbcm", 1e-6}};
        case Quantity::velocity: return {{"m/s", 1.0}, {"mm/s", 1e-3}};
        case Quantity::spin: return {{"rad/s", 1.0}};
        default: return {};
    }
}

std::string known_columns() {
    std::string list;
    for (const ColumnKind& k : kColumns) list += (list.empty() ? "" : ", ") + std::string(k.name);
    return list;
}

struct Header {
    std::vector<std::string> names;  // as written
    std::vector<double> factor;      // to SI, per column
    std::map<std::string, int> col;  // known name -> column
    int column(const std::string& name) const {
        const auto it = col.find(name);
        return it == col.end() ? -1 : it->second;
    }
};

Header parse_header(const std::vector<std::string>& fields, double scale, const std::string& where) {
    Header h;
    h.names = fields;
    std::string unit_column;  // a length column with its own unit
    for (std::size_t c = 0; c < fields.size(); ++c) {
        std::string name = fields[c], unit;
        if (const auto br = name.find('['); br != std::string::npos) {
            if (name.back() != ']' || name.find(']') != name.size() - 1)
                throw InputError(fmt::format("{}: column '{}': a unit is written name[unit], e.g. x[mm]", where,
                                             fields[c]));
            unit = name.substr(br + 1, name.size() - br - 2);
            name = name.substr(0, br);
        }
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
        const ColumnKind* kind = nullptr;
        for (const ColumnKind& k : kColumns)
            if (name == k.name) kind = &k;
        if (!kind)
            throw InputError(fmt::format("{}: unknown column '{}' (known: {}; a misspelt column is never ignored)",
                                         where, fields[c], known_columns()));
        if (h.col.count(name)) throw InputError(fmt::format("{}: column '{}' appears twice", where, name));
        h.col[name] = static_cast<int>(c);
        const auto units = units_of(kind->quantity);
        double factor = kind->quantity == Quantity::length ? scale : 1.0;
        if (!unit.empty()) {
            std::string list;
            for (const Unit& u : units) {
                list += (list.empty() ? "" : ", ") + std::string(u.name);
                if (unit == u.name) factor = u.factor;
            }
            if (units.empty())
                throw InputError(fmt::format("{}: column '{}': '{}' takes no unit", where, fields[c], name));
            if (std::none_of(units.begin(), units.end(), [&](const Unit& u) { return unit == u.name; }))
                throw InputError(fmt::format("{}: column '{}': unknown unit '{}' (allowed: {})", where, fields[c],
                                             unit, list));
            if (kind->quantity == Quantity::length) unit_column = fields[c];
        }
        h.factor.push_back(factor);
    }
    if (!unit_column.empty() && scale != 1.0)
        throw InputError(fmt::format("{}: column '{}' gives its own unit and the file's scale is {} m: give the "
                                     "length unit once (the scale or the column units)", where, unit_column, scale));
    for (const char* req : {"x", "y", "z"})
        if (!h.col.count(req))
            throw InputError(fmt::format("{}: the header must name columns x, y, z and radius (or diameter); "
                                         "missing '{}'", where, req));
    const bool radius = h.col.count("radius"), diameter = h.col.count("diameter");
    if (!radius && !diameter)
        throw InputError(fmt::format("{}: the header must name a 'radius' or 'diameter' column", where));
    if (radius && diameter)
        throw InputError(fmt::format("{}: columns 'radius' and 'diameter' both give the size: give one", where));
    for (const ColumnKind& k : kColumns)
        if (k.clump && h.col.count(k.name) && !h.col.count("shape"))
            throw InputError(fmt::format("{}: column '{}' describes clumps and needs a 'shape' column", where,
                                         k.name));
    for (const auto& group : {std::vector<const char*>{"qw", "qx", "qy", "qz"}, {"lx", "ly", "lz"}}) {
        const auto n = std::count_if(group.begin(), group.end(), [&](const char* k) { return h.col.count(k); });
        if (n != 0 && n != static_cast<long>(group.size()))
            throw InputError(fmt::format("{}: columns {}{}: give all of them or none", where, group.front(),
                                         group.size() == 4 ? ", qx, qy, qz" : ", ly, lz"));
    }
    return h;
}

// "# rheodem bed: N spheres, M clumps, ..." -> (N, M).
std::pair<std::int64_t, std::int64_t> parse_declaration(const std::string& line, const std::string& where) {
    long long n = -1, m = -1;
    const std::string rest = line.substr(line.find(kBedDeclaration) + std::string(kBedDeclaration).size());
    if (std::sscanf(rest.c_str(), " %lld spheres, %lld clumps", &n, &m) != 2 || n < 0 || m < 0)
        throw InputError(fmt::format("{}: '{}' line: expected '{} N spheres, M clumps'", where, kBedDeclaration,
                                     kBedDeclaration));
    return {n, m};
}

// An id: an integer 0 <= id < 2^62, written as digits.
std::int64_t parse_id(const std::string& text, const std::string& where) {
    std::int64_t v = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < 0 || v >= (std::int64_t{1} << 62))
        throw InputError(fmt::format("{}: column 'id': '{}' is not an integer 0 <= id < 2^62", where, text));
    return v;
}

void check_value(const std::string& row, const Header& h, const char* name, double v, const Range& range,
                 const char* unit) {
    if (h.column(name) >= 0 && !range.contains(v))
        throw InputError(fmt::format("{}: {} = {} {}: must be {} {}", row, name, v, unit, range.describe(), unit));
}

// A centre outside the vessel: beyond the bore (at any height, so above the rim too) or below the
// floor; and a sphere of radius r (0: a clump, whose centre alone is checked here) reaching
// further into the wall or the floor than vessel.max_overlap of its radius (compile() checks the
// same for every particle against every wall; here the message can name the file and line).
void check_inside(const VesselBounds& vessel, const Vec3& x, double r, const std::string& row) {
    const double rho = std::hypot(x.x, x.y);
    if (rho > vessel.radius)
        throw InputError(fmt::format("{}: centre ({}, {}, {}) m is {} m from the vessel axis, outside the bore of "
                                     "radius {} m", row, x.x, x.y, x.z, rho, vessel.radius));
    if (x.z < vessel.floor_z)
        throw InputError(fmt::format("{}: centre ({}, {}, {}) m is below the vessel floor z = {} m", row, x.x, x.y,
                                     x.z, vessel.floor_z));
    const double allowed = vessel.max_overlap * r;
    if (rho + r > vessel.radius + allowed)
        throw InputError(fmt::format("{}: the sphere at ({}, {}, {}) m of radius {} m reaches {:.3g} m into the "
                                     "vessel wall (bore radius {} m; allowed: checks.max_initial_overlap = {} of "
                                     "its radius)", row, x.x, x.y, x.z, r, rho + r - vessel.radius, vessel.radius,
                                     vessel.max_overlap));
    if (x.z - r < vessel.floor_z - allowed)
        throw InputError(fmt::format("{}: the sphere at ({}, {}, {}) m of radius {} m reaches {:.3g} m into the "
                                     "vessel floor z = {} m (allowed: checks.max_initial_overlap = {} of its "
                                     "radius)", row, x.x, x.y, x.z, r, vessel.floor_z - (x.z - r),
                                     vessel.floor_z, vessel.max_overlap));
}


// Placed spheres, hashed for the overlap tests of random placement.
class PlacementGrid {
public:
    explicit PlacementGrid(double cell) : hash_(cell) {}
    void insert(const Vec3& x, double r) {
        hash_.insert(x, pos_.size());
        pos_.push_back(x);
        rad_.push_back(r);
    }
    bool overlaps(const Vec3& x, double r) const {
        return hash_.any_near(x, [&](std::size_t i) {
            const double d = r + rad_[i];
            return norm2(pos_[i] - x) < d * d;
        });
    }

private:
    PointHash hash_;
    std::vector<Vec3> pos_;
    std::vector<double> rad_;
};

// Uniformly distributed random orientation (Shoemake 1992), from three uniform draws.
Quat random_orientation(Rng& rng) {
    const double u1 = rng.uniform(), u2 = 2 * M_PI * rng.uniform(), u3 = 2 * M_PI * rng.uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return {b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3)};
}

std::int64_t next_free_id(const ParticleSet& out) {
    std::int64_t next = 0;
    for (std::int64_t i : out.id) next = std::max(next, i + 1);
    for (const ClumpInit& c : out.clumps) next = std::max(next, c.id + 1);
    return next;
}

// Every sphere and clump member from index `spheres` / `clumps` on has a plausible radius (a size
// distribution's tail, a coarse-graining factor or a template's scale can leave the range the
// case keys are checked against).
void check_radii(const ParticleSet& out, const ClumpLibrary& lib, std::size_t spheres, std::size_t clumps,
                 const std::string& source, const char* from) {
    const Range ok = plausible::radius();
    for (std::size_t i = spheres; i < out.size(); ++i)
        if (!ok.contains(out.radius[i]))
            throw InputError(fmt::format("{}: {}: particle {} has radius {} m: must be {} m", source, from,
                                         out.id[i], out.radius[i], ok.describe()));
    for (std::size_t k = clumps; k < out.clumps.size(); ++k) {
        const ClumpShape& sh = lib.shape(out.clumps[k].shape);
        for (double r : sh.radii)
            if (!ok.contains(r))
                throw InputError(fmt::format("{}: {}: clump {} (shape '{}') has a member of radius {} m: must be {} m",
                                             source, from, out.clumps[k].id, sh.name, r, ok.describe()));
    }
}

void add_random(const Config& config, int material, ClumpLibrary& lib, ParticleSet& out) {
    const RandomFillConfig& r = config.particles.random;
    const PopulationConfig& pop = r.population;
    const bool clumps = pop.shape != "sphere";
    const int shape = clumps ? lib.index(pop.shape, pop.size.diameter, pop.where) : -1;
    // Sizes first, from their own stream (a monosized fill draws none, so positions are those of
    // a plain fill with the same seed).
    std::vector<double> rad(r.count);
    Rng size_rng(config.run.seed ^ 0x9d15712eULL);
    for (int n = 0; n < r.count; ++n) {
        if (clumps) rad[n] = lib.shape(shape).bounding_radius;
        else if (pop.size.kind == SizeDistribution::Kind::mono) rad[n] = 0.5 * pop.size.diameter;
        else rad[n] = 0.5 * pop.size.sample(size_rng);
    }
    double rmax = 0;
    for (double x : rad) rmax = std::max(rmax, x);
    for (double x : out.radius) rmax = std::max(rmax, x);
    for (const ClumpInit& c : out.clumps) rmax = std::max(rmax, lib.shape(c.shape).bounding_radius);
    PlacementGrid grid(2.0 * rmax);
    for (std::size_t i = 0; i < out.size(); ++i) grid.insert(out.position[i], out.radius[i]);
    for (const ClumpInit& c : out.clumps) grid.insert(c.position, lib.shape(c.shape).bounding_radius);
    Rng rng(config.run.seed ^ 0x5eed0f11ULL);
    std::int64_t next_id = next_free_id(out);
    const char* what = clumps ? "clumps" : "spheres";
    for (int n = 0; n < r.count; ++n) {
        const double rad_n = rad[n];
        bool placed = false;
        for (int attempt = 0; attempt < r.max_attempts && !placed; ++attempt) {
            Vec3 x;
            if (r.region == RegionKind::box) {
                const Vec3 lo = r.box_min + Vec3{rad_n, rad_n, rad_n};
                const Vec3 hi = r.box_max - Vec3{rad_n, rad_n, rad_n};
                if (hi.x < lo.x || hi.y < lo.y || hi.z < lo.z)
                    throw InputError(fmt::format("{}: particles.random: the box is smaller than "
                                                 "one particle of radius {} m", config.source, rad_n));
                x = {rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y), rng.uniform(lo.z, hi.z)};
            } else {
                const double rr = r.cylinder_radius - rad_n;
                if (rr <= 0 || r.z_max - r.z_min < 2 * rad_n)
                    throw InputError(fmt::format("{}: particles.random: the cylinder region is "
                                                 "smaller than one particle of radius {} m",
                                                 config.source, rad_n));
                // Uniform in the disc: rejection sampling in the square.
                double px, py;
                do {
                    px = rng.uniform(-rr, rr);
                    py = rng.uniform(-rr, rr);
                } while (px * px + py * py > rr * rr);
                x = {r.center_x + px, r.center_y + py, rng.uniform(r.z_min + rad_n, r.z_max - rad_n)};
            }
            if (grid.overlaps(x, rad_n)) continue;
            grid.insert(x, rad_n);
            if (clumps) {
                ClumpInit c;
                c.shape = shape;
                c.position = x;
                c.velocity = config.particles.initial_velocity;
                c.orientation = random_orientation(rng);
                c.material = material;
                c.id = next_id++;
                out.clumps.push_back(c);
            } else {
                out.add(x, config.particles.initial_velocity, {}, rad_n, material, next_id++);
            }
            placed = true;
        }
        if (!placed)
            throw InputError(fmt::format(
                "{}: particles.random: placed only {} of {} {} without overlap after {} "
                "attempts each; enlarge the region or lower particles.random.count",
                config.source, n, r.count, what, r.max_attempts));
    }
}

void add_lattice(const Config& config, int material, ParticleSet& out) {
    const LatticeConfig& l = config.particles.lattice;
    Rng rng(config.run.seed ^ 0x1a771ceULL);
    const double gap = std::max(0.0, l.spacing - 2.0 * l.radius);
    std::int64_t next_id = next_free_id(out);
    for (int k = 0; k < l.count[2]; ++k)
        for (int j = 0; j < l.count[1]; ++j)
            for (int i = 0; i < l.count[0]; ++i) {
                Vec3 x = l.origin + Vec3{i * l.spacing, j * l.spacing, k * l.spacing};
                if (l.jitter > 0) {
                    const double a = 0.5 * l.jitter * gap;
                    x += Vec3{rng.uniform(-a, a), rng.uniform(-a, a), rng.uniform(-a, a)};
                }
                out.add(x, config.particles.initial_velocity, {}, l.radius, material, next_id++);
            }
}

}  // namespace

std::string bed_sidecar_path(const std::string& csv_path) {
    const std::size_t n = csv_path.size();
    if (n > 4 && csv_path.compare(n - 4, 4, ".csv") == 0) return csv_path.substr(0, n - 4) + ".json";
    return csv_path + ".json";
}

void read_particle_file(const std::string& path, double scale, const MaterialLookup& lookup,
                        int default_material, ParticleSet& out, const ShapeLookup& shapes,
                        const std::optional<VesselBounds>& vessel) {
    require_regular_file(path, "particle file");
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open the particle file", path));
    std::string line;
    int line_no = 0;
    std::optional<Header> header;
    // (spheres, clumps): from the sidecar, or from the first line of an old bed
    std::optional<std::pair<std::int64_t, std::int64_t>> declared = sidecar_counts(path);
    const bool from_sidecar = declared.has_value();
    std::unordered_map<std::int64_t, int> id_line;                    // id -> line (0: earlier source)
    for (std::int64_t i : out.id) id_line.emplace(i, 0);
    for (const ClumpInit& c : out.clumps) id_line.emplace(c.id, 0);
    std::int64_t next_id = next_free_id(out);
    std::int64_t spheres_read = 0, clumps_read = 0;
    bool last_line_ended = true;  // of the last row
    int last_row = 0;
    while (std::getline(in, line)) {
        ++line_no;
        const std::string where = fmt::format("{}:{}", path, line_no);
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos) continue;
        if (line[first] == '#') {
            if (!header && line.find(kBedDeclaration) != std::string::npos) {
                const auto in_file = parse_declaration(line, where);
                if (declared && *declared != in_file)
                    throw InputError(fmt::format("{}: the '{}' line declares {} spheres and {} clumps, its sidecar "
                                                 "{} {} and {}: one of them is not this bed's", where,
                                                 kBedDeclaration, in_file.first, in_file.second,
                                                 bed_sidecar_path(path), declared->first, declared->second));
                declared = in_file;
            }
            continue;
        }
        auto fields = split_fields(line, where);
        if (!header) {
            header = parse_header(fields, scale, where);
            continue;
        }
        const Header& h = *header;
        last_line_ended = !in.eof();  // getline stopped at a line end, not at the end of the file
        last_row = line_no;
        if (fields.size() != h.names.size())
            throw InputError(fmt::format("{}: {} fields, the header has {} (every row gives every column)",
                                         where, fields.size(), h.names.size()));
        auto num = [&](const char* name, double def) {
            const int c = h.column(name);
            if (c < 0) return def;
            double v;
            if (!parse_double(fields[c], v) || !std::isfinite(v))
                throw InputError(fmt::format("{}: column '{}': '{}' is not a finite number", where,
                                             h.names[c], fields[c]));
            return v * h.factor[c];
        };
        std::int64_t ident = next_id;
        if (const int c = h.column("id"); c >= 0) {
            ident = parse_id(fields[c], where);
        } else {
            ++next_id;
        }
        const std::string row = fmt::format("{} (id {})", where, ident);
        if (const auto [it, fresh] = id_line.emplace(ident, line_no); !fresh)
            throw InputError(fmt::format("{}: id {} is already used by {}: ids must be unique", where, ident,
                                         it->second > 0 ? fmt::format("line {}", it->second)
                                                        : std::string("a particle of an earlier source")));
        const Vec3 x{num("x", 0), num("y", 0), num("z", 0)};
        for (const char* k : {"x", "y", "z"})
            check_value(row, h, k, num(k, 0), plausible::coordinate(), "m");
        const double r = h.column("radius") >= 0 ? num("radius", 0) : 0.5 * num("diameter", 0);
        if (!plausible::radius().contains(r))
            throw InputError(fmt::format("{}: radius = {} m: must be {} m (diameters {} m)", row, r,
                                         plausible::radius().describe(), plausible::diameter().describe()));
        Vec3 v{num("vx", 0), num("vy", 0), num("vz", 0)};
        Vec3 w{num("wx", 0), num("wy", 0), num("wz", 0)};
        for (const char* k : {"vx", "vy", "vz"}) check_value(row, h, k, num(k, 0), plausible::particle_speed(), "m/s");
        for (const char* k : {"wx", "wy", "wz"}) check_value(row, h, k, num(k, 0), plausible::particle_spin(), "rad/s");
        int mat = default_material;
        if (const int c = h.column("material"); c >= 0) {
            mat = lookup(fields[c], where);  // a name or an index
        }
        const int shape_col = h.column("shape");
        if (vessel) check_inside(*vessel, x, shape_col >= 0 && fields[shape_col] != "-" ? 0.0 : r, row);
        if (shape_col >= 0 && fields[shape_col] != "-") {
            if (!shapes)
                throw InputError(fmt::format("{}: a clump row (shape '{}') where clumps cannot be "
                                             "read", where, fields[shape_col]));
            const double d = num("shape_diameter", 0);
            if (d != 0.0 && !plausible::diameter().contains(d))
                throw InputError(fmt::format("{}: shape_diameter = {} m: must be 0 (the template's own size) or {} m",
                                             row, d, plausible::diameter().describe()));
            ClumpInit c;
            c.shape = shapes(fields[shape_col], d, where);
            c.position = x;
            c.velocity = v;
            c.angular_velocity = w;
            Quat q{num("qw", 1), num("qx", 0), num("qy", 0), num("qz", 0)};
            const double len = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
            if (!(len > 0.5 && len < 1.5))
                throw InputError(fmt::format("{}: orientation ({}, {}, {}, {}) is not a unit "
                                             "quaternion", row, q.w, q.x, q.y, q.z));
            c.orientation = q;
            if (h.column("lx") >= 0) {
                c.has_angular_momentum = true;
                c.angular_momentum = {num("lx", 0), num("ly", 0), num("lz", 0)};
            }
            c.material = mat;
            c.id = ident;
            out.clumps.push_back(c);
            ++clumps_read;
        } else {
            out.add(x, v, w, r, mat, ident);
            ++spheres_read;
        }
    }
    if (in.bad()) throw InputError(fmt::format("{}: read error after line {}", path, line_no));
    if (!header) throw InputError(fmt::format("{}: no header line (the column names) and no particles", path));
    if (spheres_read + clumps_read == 0) throw InputError(fmt::format("{}: no particles in the file", path));
    if (declared) {
        if (declared->first != spheres_read || declared->second != clumps_read)
            throw InputError(fmt::format(
                "{}: the file declares {} spheres and {} clumps ({}) but holds {} sphere rows and {} clump "
                "rows: it is incomplete (cut short) or was edited; write it again", path, declared->first,
                declared->second,
                from_sidecar ? fmt::format("its sidecar {}", bed_sidecar_path(path))
                             : fmt::format("'{}' line", kBedDeclaration),
                spheres_read, clumps_read));
        if (!last_line_ended)
            throw InputError(fmt::format("{}:{}: the last row has no line end: the file was cut short (a bed "
                                         "file always ends with one)", path, last_row));
    }
}

void build_particles(const Config& config, const MaterialLookup& lookup, ClumpLibrary& lib,
                     ParticleSet& out) {
    const int def_mat = lookup(config.particles.material, "particles.material");
    std::int64_t next_id = 0;
    std::optional<VesselBounds> vessel;
    if (config.vessel_diameter > 0)
        vessel = VesselBounds{0.5 * config.vessel_diameter, config.vessel_floor_z, config.checks.max_initial_overlap};
    for (std::size_t i = 0; i < config.particles.spheres.size(); ++i) {
        const SphereConfig& s = config.particles.spheres[i];
        const std::string where = fmt::format("particles.spheres[{}]", i);
        const int mat = lookup(s.material, where + ".material");
        if (vessel) check_inside(*vessel, s.position, s.radius, fmt::format("{}: {}", config.source, where));
        out.add(s.position, s.velocity, s.angular_velocity, s.radius, mat, next_id++);
    }
    const std::filesystem::path base = std::filesystem::path(config.source).parent_path();
    std::size_t spheres_before = out.size(), clumps_before = out.clumps.size();
    for (const auto& f : config.particles.files) {
        std::filesystem::path p(f.path);
        std::error_code ec;  // names the file system rejects count as missing files
        if (p.is_relative() && !base.empty() && !std::filesystem::exists(p, ec)) p = base / p;
        require_regular_file(p.string(), "particle file");
        if (!std::filesystem::is_regular_file(p, ec))
            throw InputError(fmt::format("{}: particles.files path = \"{}\": no such file ({} relative to "
                                         "the case file or the working directory)", config.source, f.path,
                                         p.string()));
        try {
            read_particle_file(p.string(), f.scale, lookup, def_mat, out,
                               [&](const std::string& name, double d, const std::string& where) {
                                   return lib.index(name, d, where);
                               }, vessel);
        } catch (const InputError& e) {  // name the case that reads the file too
            throw InputError(fmt::format("{}: {}", config.source, e.what()));
        }
    }
    check_radii(out, lib, spheres_before, clumps_before, config.source, "particles.files");
    spheres_before = out.size();
    clumps_before = out.clumps.size();
    for (const ClumpConfig& cc : config.particles.clumps) {
        ClumpInit c;
        c.shape = lib.index(cc.shape, cc.diameter, cc.where + ".shape");
        c.position = cc.position;
        c.velocity = cc.velocity;
        c.angular_velocity = cc.angular_velocity;
        c.orientation = cc.orientation;
        c.material = lookup(cc.material, cc.where + ".material");
        c.id = next_free_id(out);
        out.clumps.push_back(c);
    }
    check_radii(out, lib, spheres_before, clumps_before, config.source, "particles.clumps");
    spheres_before = out.size();
    if (config.particles.lattice.enabled) add_lattice(config, def_mat, out);
    check_radii(out, lib, spheres_before, out.clumps.size(), config.source, "particles.lattice");
    spheres_before = out.size();
    clumps_before = out.clumps.size();
    if (config.particles.random.enabled) add_random(config, def_mat, lib, out);
    check_radii(out, lib, spheres_before, clumps_before, config.source,
                config.fill.enabled ? "particles.fill" : "particles.random");
}

}  // namespace rheo
