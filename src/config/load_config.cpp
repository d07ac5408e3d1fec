// load_config.cpp: the case-file schema. One function per section; each key is read once,
// through TomlReader, with its default, unit and allowed range. docs/config.md mirrors this file.
#include "config/load_config.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/input_file.h"
#include "config/program_presets.h"
#include "config/read_population.h"
#include "config/toml_reader.h"
#include "core/error.h"

namespace rheo {

std::vector<MaterialConfig> default_materials() {
    // Table 1 of the paper: particle (E_p = 0.02 GPa, nu = 0.2, rho = 2500), stainless-steel
    // blade (190 GPa, 0.30, 7900 kg/m^3 handbook density), borosilicate-glass vessel (64 GPa,
    // 0.25, 2230 kg/m^3 handbook density). Wall densities do not enter any contact law.
    return {{"particle", 2.0e7, 0.2, 2500.0},
            {"blade", 1.9e11, 0.30, 7900.0},
            {"vessel", 6.4e10, 0.25, 2230.0}};
}

std::vector<PairConfig> default_pairs() {
    // Table 1: e_pp = 0.85, e_pb = e_pv = 0.7; mu_s-pb = mu_s-pv = 0.30, mu_s-pp = 0.05 (baseline of
    // the varied 0.05-0.50); mu_r-pb = mu_r-pv = 0.05, mu_r-pp = 0.05 (baseline of 0.05-0.45);
    // k_pb = k_pv = 50 J/m^3, k_pp = 1e5 J/m^3 (baseline of 10-1e5).
    // The other keys are at the table's defaults (contact/models.h kPairKeys).
    auto pair = [](const char* a, const char* b, double e, double mu, double mu_r, double k) {
        PairConfig p(a, b);
        p.restitution = e;
        p.friction = mu;
        p.rolling_friction = mu_r;
        p.cohesion_energy_density = k;
        return p;
    };
    return {pair("particle", "particle", 0.85, 0.05, 0.05, 1.0e5),
            pair("particle", "blade", 0.7, 0.30, 0.05, 50.0),
            pair("particle", "vessel", 0.7, 0.30, 0.05, 50.0)};
}

namespace {

// Ranges of this schema beyond config/range.h's plausible ones.
const Range kSegmentTime = Range::open_closed(0.0, 1e5);          // a motion segment or settling, s

Range range_of(const Bounds& b) {
    Range r;
    if (std::isfinite(b.lo)) r.lo = b.lo;
    if (std::isfinite(b.hi)) r.hi = b.hi;
    r.lo_open = b.lo_open;
    r.hi_open = b.hi_open;
    return r;
}

void read_run(const Section& s, RunConfig& run) {
    run.seed = static_cast<std::uint64_t>(
        s.integer("seed", 1, Range::non_negative(), "random seed"));
    run.dt = s.number("dt", 0.0, plausible::time_step(), "time step in s");
    run.rayleigh_fraction = s.number("rayleigh_fraction", 0.2, Range::closed(1e-3, 1.0),
                                     "fraction of the Rayleigh time");
    if (s.has("dt") && s.has("rayleigh_fraction"))
        s.fail("rayleigh_fraction",
               fmt::format("= {} conflicts with run.dt = {} s: give one of them (dt fixes the "
                           "time step, rayleigh_fraction derives it from the Rayleigh time)",
                           run.rayleigh_fraction, run.dt));
    run.duration = s.number("duration", 0.0, plausible::time(), "simulated time in s");
    run.steps = s.integer("steps", 0, Range::closed(0, plausible::kMaxSteps), "number of steps");
    run.threads = static_cast<int>(s.integer("threads", 0, Range::closed(0, 4096),
                                             "0 = all cores"));
    run.gravity = s.vec3("gravity", {0, 0, -9.81}, plausible::gravity(), "m/s^2");
    run.simd = s.boolean("simd", true);
}

// One sub-model name per family, from the contact model table (contact/models.h).
void read_contact(const Section& s, ContactConfig& c) {
    const ContactTable& table = contact_table();
    auto model = [&](Family f, const char* def) {
        const std::string name = s.choice(family_name(f), def, table.names(f));
        return table.model(f, name)->id;
    };
    c.models.normal = static_cast<NormalModel>(model(Family::normal, "hertz"));
    c.models.tangential = static_cast<TangentialModel>(model(Family::tangential, "history"));
    c.models.cohesion = static_cast<CohesionModel>(model(Family::cohesion, "none"));
    c.models.rolling = static_cast<RollingModel>(model(Family::rolling, "none"));
    c.limit_force = s.boolean("limit_force", false);
    c.tangential_damping = s.boolean("tangential_damping", true);
    c.tangential_reduce = s.boolean("tangential_reduce", false);
    // The mesh contact semantics: a preset of the four keys after it, each of which can be set alone
    // (docs/validation-liggghts.md: one key per rule in which LIGGGHTS 3.8 differs).
    c.mesh_semantics = s.choice("mesh_semantics", "rheodem", {"rheodem", "liggghts"});
    const bool lig = c.mesh_semantics == "liggghts";
    c.mesh_coplanar_tolerance = s.number("mesh_coplanar_tolerance", lig ? 1e-5 : 1e-9, Range::closed(0.0, 0.01),
                                         "1 - n1.n2 below which mesh triangles are coplanar (LIGGGHTS: 1e-5)");
    c.mesh_liggghts_features = s.choice("mesh_features", lig ? "liggghts" : "rheodem", {"rheodem", "liggghts"}) ==
                               "liggghts";
    c.mesh_rolling_relative = s.choice("mesh_rolling_spin", lig ? "particle" : "relative",
                                       {"relative", "particle"}) == "relative";
    c.mesh_rolling_reaction = s.boolean("mesh_rolling_reaction", !lig);
}

// A generated blade's tip diameter: 0 (the preset's) or 1 mm to 1 m.
double blade_diameter(const Section& s) {
    const double d = s.number("diameter", 0.0, Range::closed(0.0, 1.0), "blade tip diameter in m; 0 = the preset's");
    if (d != 0.0 && d < 1e-3) s.fail("diameter", fmt::format("= {}: must be 0 (the preset's) or 1e-3 <= x <= 1 (m)", d));
    return d;
}

bool valid_name(const std::string& n) {
    if (n.empty()) return false;
    for (char ch : n)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
    return true;
}

void read_materials(const Section& root, std::vector<MaterialConfig>& mats) {
    mats = default_materials();
    const Section s = root.section("materials");
    for (const std::string& name : s.table_keys()) {
        if (!valid_name(name))
            s.fail(name, "material names use letters, digits and '_' only");
        const Section m = s.section(name);
        MaterialConfig* mat = nullptr;
        for (auto& d : mats)
            if (d.name == name) mat = &d;
        const bool is_default = mat != nullptr;
        if (!mat) {
            mats.push_back({name, 0, 0, 0});
            mat = &mats.back();
        }
        auto get = [&](const char* key, double def, const Range& r, const char* what) {
            return is_default ? m.number(key, def, r, what) : m.required_number(key, r, what);
        };
        mat->youngs_modulus = get("youngs_modulus", mat->youngs_modulus, Range::positive(),
                                  "Young's modulus in Pa");
        mat->poisson_ratio = get("poisson_ratio", mat->poisson_ratio, Range::open(-1.0, 0.5),
                                 "Poisson ratio");
        mat->density = get("density", mat->density, Range::positive(), "density in kg/m^3");
    }
    // Record the defaults that were not overridden too, for the resolved configuration.
    for (const auto& mat : mats) {
        const Section m = s.section(mat.name);
        m.number("youngs_modulus", mat.youngs_modulus);
        m.number("poisson_ratio", mat.poisson_ratio);
        m.number("density", mat.density);
    }
}

// Every [pairs] key of the contact model table, in its order; a key the case gives that no
// selected sub-model reads is a warning (docs/config.md).
void read_pairs(const Section& root, const std::vector<MaterialConfig>& mats, const ContactModels& models,
                std::vector<PairConfig>& pairs, std::vector<std::string>& warnings) {
    const ContactTable& table = contact_table();
    pairs = default_pairs();
    const Section s = root.section("pairs");
    auto known_material = [&](const std::string& n) {
        for (const auto& m : mats)
            if (m.name == n) return true;
        return false;
    };
    for (const std::string& key : s.table_keys()) {
        const auto dash = key.find('-');
        if (dash == std::string::npos || key.find('-', dash + 1) != std::string::npos)
            s.fail(key, "pair tables are named MATERIAL-MATERIAL, e.g. [pairs.particle-blade]");
        const std::string a = key.substr(0, dash), b = key.substr(dash + 1);
        for (const auto& n : {a, b})
            if (!known_material(n)) {
                std::string list;
                for (const auto& m : mats) list += (list.empty() ? "" : ", ") + m.name;
                s.fail(key, fmt::format("unknown material '{}' (defined: {})", n, list));
            }
        PairConfig* pc = nullptr;
        for (auto& p : pairs)
            if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) pc = &p;
        const bool is_default = pc != nullptr;
        if (!pc) {
            pairs.emplace_back(a, b);
            pc = &pairs.back();
        }
        const Section p = s.section(key);
        for (const PairKey& k : table.keys) {
            double& v = k.of(*pc);
            v = k.required && !is_default ? p.required_number(k.name, range_of(k.range), k.what)
                                          : p.number(k.name, v, range_of(k.range), k.what);
            if (p.has(k.name) && !table.used(models, k.name))
                warnings.push_back(fmt::format(
                    "{}: key '{}' = {} has no effect: it is read by {}, and the case has {}", p.where(k.name),
                    p.key_path(k.name), v, table.users(k.name), table.selected(models, k.name)));
        }
    }
    for (const auto& pc : pairs) {  // resolved configuration shows every pair
        const Section p = s.section(pc.a + "-" + pc.b);
        for (const PairKey& k : table.keys) p.number(k.name, k.of(pc));
    }
}

void read_vessel(const Section& root, Config& c) {
    std::vector<WallConfig>& walls = c.walls;
    const Section s = root.section("vessel");
    const std::string preset = s.choice("preset", "none", {"none", "ft4-25mm", "ft4-50mm", "custom"});
    double diameter = 0, height = 0, nominal = 0;
    // Split-vessel nominal volumes: 25 mm x 25 mL (50.93 mm) and 50 mm x 160 mL (81.49 mm).
    if (preset == "ft4-25mm") { diameter = 0.025; height = 0.085; nominal = 25e-6 / (M_PI * 0.0125 * 0.0125); }
    if (preset == "ft4-50mm") { diameter = 0.050; height = 0.120; nominal = 160e-6 / (M_PI * 0.025 * 0.025); }
    diameter = s.number("diameter", diameter, plausible::vessel(), "bore in m");
    c.vessel_height_given = s.has("height");
    height = s.number("height", height, plausible::vessel(), "wall height in m");
    const std::string material = s.string("material", "vessel");
    const double floor_z = s.number("floor_z", 0.0, plausible::coordinate(), "floor height in m");
    const bool as_mesh = s.boolean("mesh", false);
    if (preset == "none") return;
    c.vessel_diameter = diameter;
    c.vessel_floor_z = floor_z;
    c.vessel_nominal_height = nominal;
    if (diameter <= 0) s.fail("diameter", "must be > 0 for a vessel (m)");
    if (height <= 0) s.fail("height", "must be > 0 for a vessel (m)");
    WallConfig floor;
    floor.name = "vessel_floor";
    floor.kind = WallKind::plane;
    floor.material = material;
    floor.point = {0, 0, floor_z};
    floor.normal = {0, 0, 1};
    WallConfig side;
    side.name = "vessel_wall";
    side.kind = WallKind::cylinder;
    side.material = material;
    side.radius = 0.5 * diameter;
    side.z_min = floor_z;
    side.z_max = floor_z + height;
    if (as_mesh) {
        // The same vessel as a static triangle mesh body named "vessel" (docs/config.md).
        MeshConfig mc;
        mc.name = "vessel";
        mc.preset = "vessel";
        mc.blade_diameter = diameter;
        mc.vessel_height = height;
        mc.vessel_floor_z = floor_z;
        mc.material = material;
        c.meshes.push_back(mc);
        return;
    }
    walls.push_back(floor);
    walls.push_back(side);
}

void read_walls(const Section& root, std::vector<WallConfig>& walls) {
    int index = 0;
    for (const Section& w : root.array_of_tables("walls")) {
        WallConfig wc;
        wc.name = w.string("name", fmt::format("wall{}", index++));
        const std::string kind = w.choice("kind", "plane", {"plane", "cylinder"});
        wc.material = w.string("material", "vessel");
        if (kind == "plane") {
            wc.kind = WallKind::plane;
            wc.point = w.vec3("point", {0, 0, 0}, plausible::coordinate(), "m");
            wc.normal = w.vec3("normal", {0, 0, 1});
            if (norm(wc.normal) == 0.0) w.fail("normal", "must not be the zero vector");
            wc.velocity = w.vec3("velocity", {0, 0, 0}, plausible::wall_speed(), "m/s");
        } else {
            wc.kind = WallKind::cylinder;
            wc.center_x = w.number("center_x", 0.0, plausible::coordinate(), "m");
            wc.center_y = w.number("center_y", 0.0, plausible::coordinate(), "m");
            wc.radius = w.required_number("radius", plausible::extent(), "inner radius in m");
            wc.z_min = w.required_number("z_min", plausible::coordinate(), "m");
            wc.z_max = w.required_number("z_max", plausible::coordinate(), "m");
            if (wc.z_max <= wc.z_min) w.fail("z_max", "must be greater than z_min");
        }
        walls.push_back(wc);
    }
}

void read_motion(const Section& m, MotionSegmentConfig& seg) {
    const std::string kind = m.choice("kind", "move", {"move", "helix", "pause"});
    seg.label = m.string("label", kind);
    if (kind == "pause") {
        seg.kind = MotionKind::pause;
        seg.duration = m.required_number("duration", kSegmentTime, "s");
    } else if (kind == "move") {
        seg.kind = MotionKind::move;
        seg.duration = m.required_number("duration", kSegmentTime, "s");
        seg.velocity = m.vec3("velocity", {0, 0, 0}, plausible::wall_speed(), "m/s");
        seg.angular_velocity = m.number("angular_velocity", 0.0, plausible::wall_spin(), "rad/s");
    } else {
        seg.kind = MotionKind::helix;
        seg.down = m.choice("direction", "down", {"down", "up"}) == "down";
        seg.tip_speed = m.number("tip_speed", 0.1, plausible::tip_speed(), "blade tip speed in m/s");
        seg.helix_angle_deg = m.number("helix_angle_deg", seg.down ? -5.0 : 5.0,
                                       Range::open(-90.0, 90.0), "helix angle in degrees");
        if (seg.helix_angle_deg == 0.0)
            m.fail("helix_angle_deg", "= 0: a helix needs a non-zero angle (use kind = \"move\")");
        const int given = m.has("distance") + m.has("duration") + m.has("to_height");
        if (given != 1)
            m.fail("distance", "give exactly one of distance (m), duration (s) or to_height (m)");
        seg.distance = m.number("distance", 0.0, plausible::extent(), "axial travel in m");
        seg.duration = m.number("duration", 0.0, kSegmentTime, "s");
        seg.has_to_height = m.has("to_height");
        seg.to_height = m.number("to_height", 0.0, plausible::coordinate(), "m");
    }
}

// [meshes.servo]: a load-controlled body (docs/mesh.md "Servo bodies").
void read_servo(const Section& body, MeshConfig& mc) {
    const Section s = body.section("servo");
    if (!s.present()) return;
    ServoConfig& c = mc.servo;
    c.enabled = true;
    c.stress = s.required_number("stress", Range::open_closed(0.0, 1e8), "target normal stress in Pa");
    c.area = s.number("area", 0.0, Range::closed(0.0, 100.0), "loaded area in m^2 (0: pi R^2 of the body)");
    c.max_speed = s.number("max_speed", 0.01, Range::open_closed(0.0, 10.0), "largest axial speed in m/s");
    c.gain = s.number("gain", 1.0, Range::open_closed(0.0, 1e3), "proportional gain");
    c.ramp_time = s.number("ramp_time", 0.0, Range::closed(0.0, 1e5), "s");
    c.omega = s.number("omega", 0.0, plausible::wall_spin(), "rad/s");
    if (!mc.motion.empty())
        s.fail("stress", "a servo body has no [[meshes.motion]] segments (the servo alone moves it)");
}

void read_meshes(const Section& root, std::vector<MeshConfig>& meshes) {
    int index = 0;
    for (const Section& s : root.array_of_tables("meshes")) {
        MeshConfig mc;
        mc.name = s.string("name", fmt::format("mesh{}", index++));
        if (!valid_name(mc.name)) s.fail("name", "mesh names use letters, digits and '_' only");
        mc.preset = s.choice("preset", "none", {"none", "ft4-48mm", "ft4-23.5mm"});
        mc.stl = s.string("stl", "");
        if (mc.preset == "none" && mc.stl.empty())
            s.fail("stl", "give an STL file, or a preset (\"ft4-48mm\", \"ft4-23.5mm\")");
        if (mc.preset != "none" && !mc.stl.empty())
            s.fail("stl", "give a preset or an STL file, not both");
        mc.scale = s.number("scale", 1.0, plausible::length_unit(), "STL length unit in m");
        mc.blade_diameter = blade_diameter(s);
        mc.blade_count = static_cast<int>(s.integer("blades", 2, Range::closed(1, 12), "arms"));
        mc.material = s.string("material", "blade");
        mc.position = s.vec3("position", {0, 0, 0}, plausible::coordinate(), "m");
        mc.axis = s.vec3("axis", {0, 0, 1});
        if (norm(mc.axis) == 0.0) s.fail("axis", "must not be the zero vector");
        mc.two_sided = s.boolean("two_sided", !mc.stl.empty());
        for (const Section& m : s.array_of_tables("motion")) {
            MotionSegmentConfig seg;
            read_motion(m, seg);
            mc.motion.push_back(seg);
        }
        read_servo(s, mc);
        meshes.push_back(mc);
    }
}

double radius_of(const Section& s, bool required) {
    // A size is given as `radius` or as `diameter` (m).
    if (s.has("radius") && s.has("diameter")) s.fail("diameter", "give radius or diameter, not both");
    if (s.has("diameter"))
        return 0.5 * s.number("diameter", 0.0, plausible::diameter(), "particle diameter in m");
    if (required && !s.has("radius")) s.fail("radius", "is required (or diameter), in m");
    return s.number("radius", 0.0, plausible::radius(), "particle radius in m");
}

void read_particles(const Section& root, ParticlesConfig& pc) {
    const Section s = root.section("particles");
    pc.material = s.string("material", "particle");
    pc.initial_velocity = s.vec3("initial_velocity", {0, 0, 0}, plausible::particle_speed(), "m/s");
    for (const Section& sp : s.array_of_tables("spheres")) {
        SphereConfig c;
        c.position = sp.required_vec3("position", plausible::coordinate(), "m");
        c.velocity = sp.vec3("velocity", {0, 0, 0}, plausible::particle_speed(), "m/s");
        c.angular_velocity = sp.vec3("angular_velocity", {0, 0, 0}, plausible::particle_spin(), "rad/s");
        c.radius = radius_of(sp, true);
        c.material = sp.string("material", pc.material);
        pc.spheres.push_back(c);
    }
    for (const Section& f : s.array_of_tables("files")) {
        ParticleFileConfig c;
        c.path = f.string("path", "");
        if (c.path.empty()) f.fail("path", "is required (a CSV or text particle file)");
        c.scale = f.number("scale", 1.0, plausible::length_unit(), "length unit of the file in m");
        pc.files.push_back(c);
    }
    const Section lat = s.section("lattice");
    if (lat.present()) {
        LatticeConfig& l = pc.lattice;
        l.enabled = true;
        l.origin = lat.required_vec3("origin", plausible::coordinate(), "m");
        const auto* node = lat.has("count") ? &lat : nullptr;
        if (!node) lat.fail("count", "is required: [nx, ny, nz]");
        const Vec3 cnt = lat.vec3("count", {0, 0, 0});
        for (double c : {cnt.x, cnt.y, cnt.z})
            if (c < 1 || c != static_cast<int>(c) || c > 1e6)
                lat.fail("count", "must be three integers >= 1");
        if (cnt.x * cnt.y * cnt.z > 1e8)
            lat.fail("count", fmt::format("{:g} spheres in all: at most 1e8", cnt.x * cnt.y * cnt.z));
        l.count = {static_cast<int>(cnt.x), static_cast<int>(cnt.y), static_cast<int>(cnt.z)};
        l.radius = radius_of(lat, true);
        l.spacing = lat.number("spacing", 2.0 * l.radius, plausible::extent(), "centre spacing in m");
        l.jitter = lat.number("jitter", 0.0, Range::closed(0.0, 1.0), "fraction of the gap");
    }
    const Section rnd = s.section("random");
    if (rnd.present()) {
        RandomFillConfig& r = pc.random;
        r.enabled = true;
        const std::string region = rnd.choice("region", "box", {"box", "cylinder"});
        r.count = static_cast<int>(rnd.integer("count", 0, Range::closed(1, plausible::kMaxParticles), "particles"));
        if (!rnd.has("count")) rnd.fail("count", "is required (number of particles)");
        r.radius = rnd.section("size").present() ? 0.0 : radius_of(rnd, true);
        r.population = read_population(rnd, 2.0 * r.radius, true);
        r.max_attempts = static_cast<int>(rnd.integer("max_attempts", 1000, Range::closed(1, 1e7)));
        if (region == "box") {
            r.region = RegionKind::box;
            r.box_min = rnd.required_vec3("min", plausible::coordinate(), "m");
            r.box_max = rnd.required_vec3("max", plausible::coordinate(), "m");
        } else {
            r.region = RegionKind::cylinder;
            r.center_x = rnd.number("center_x", 0.0, plausible::coordinate(), "m");
            r.center_y = rnd.number("center_y", 0.0, plausible::coordinate(), "m");
            r.cylinder_radius = rnd.required_number("radius_region", plausible::extent(),
                                                    "cylinder region radius in m");
            r.z_min = rnd.required_number("z_min", plausible::coordinate(), "m");
            r.z_max = rnd.required_number("z_max", plausible::coordinate(), "m");
        }
    }
    read_clump_keys(s, pc);
}

void read_fill(const Section& root, Config& c) {
    const Section s = root.section("particles").section("fill");
    FillConfig& f = c.fill;
    if (!s.present()) return;
    f.enabled = true;
    const int given = s.has("count") + s.has("mass") + s.has("bed_height");
    if (given != 1) s.fail("count", "give exactly one of count, mass (kg) or bed_height (m)");
    f.count = static_cast<int>(s.integer("count", 0, Range::closed(1, plausible::kMaxParticles), "spheres"));
    f.mass = s.number("mass", 0.0, Range::open_closed(0.0, 1e3), "bed mass in kg");
    f.bed_height = s.number("bed_height", 0.0, Range::open_closed(0.0, 10.0), "settled bed height in m");
    f.packing_fraction = s.number("packing_fraction", 0.58, Range::open(0.0, 0.75),
                                  "settled solid fraction used to turn bed_height into a count");
    f.insertion_fraction = s.number("insertion_fraction", 0.25, Range::open(0.0, 0.35),
                                    "solid fraction of the random insertion region");
    f.diameter = s.section("size").present()
                     ? 0.0
                     : s.required_number("diameter", plausible::diameter(),
                                         "particle diameter in m (volume-equivalent for clumps)");
    f.population = read_population(s, f.diameter, true);
    f.cohesion = s.boolean("cohesion", false);
    f.settle_speed = s.number("settle_speed", 2e-3, Range::open_closed(0.0, 10.0), "RMS speed in m/s");
    f.settle_min_time = s.number("settle_min_time", 0.05, plausible::time(), "s");
    f.settle_max_time = s.number("settle_max_time", 3.0, kSegmentTime, "s");
    if (c.vessel_diameter <= 0)
        s.fail("count", "filling needs a [vessel] (preset = \"ft4-25mm\" or \"ft4-50mm\")");
    if (c.particles.random.enabled)
        s.fail("count", "give [particles.fill] or [particles.random], not both");
    // Scale the population first so that counts from mass or bed height use the coarse grains.
    apply_coarse_grain(c);
    const double vp = population_mean_volume(f.population, c.particles);
    const double r = population_bounding_radius(f.population, c.particles);
    const double vb = 4.0 / 3.0 * M_PI * r * r * r;  // placement volume: the bounding sphere
    const double rv = 0.5 * c.vessel_diameter;
    double density = 0;
    for (const auto& m : c.materials)
        if (m.name == c.particles.material) density = m.density;
    if (!(density > 0))
        s.fail("diameter", fmt::format("particles.material = \"{}\" is not a defined material",
                                       c.particles.material));
    // Spheres the mass or bed height asks for, capped like `count` (and before the cast to int).
    auto resolved_count = [&](const char* key, double n) {
        if (!(n <= 1e8))
            s.fail(key, fmt::format("asks for {:.3g} spheres of diameter {} m: at most 1e8", n, f.diameter));
        return static_cast<int>(std::llround(n));
    };
    if (f.mass > 0) f.count = resolved_count("mass", f.mass / (density * vp));
    if (f.bed_height > 0)
        f.count = resolved_count("bed_height", f.packing_fraction * M_PI * rv * rv * f.bed_height / vp);
    if (f.count < 1) s.fail("count", "the bed would hold no particle");
    if (!(r < rv)) s.fail("diameter", fmt::format("a particle ({:.4g} m across) does not fit in the vessel", 2 * r));
    // Insertion region: the vessel bore, tall enough to hold the particles' bounding spheres at
    // insertion_fraction.
    RandomFillConfig& rf = c.particles.random;
    rf.enabled = true;
    rf.region = RegionKind::cylinder;
    rf.center_x = rf.center_y = 0;
    rf.cylinder_radius = rv;
    rf.z_min = c.vessel_floor_z;
    rf.z_max = c.vessel_floor_z + 2 * r + f.count * vb / (f.insertion_fraction * M_PI * (rv - r) * (rv - r));
    rf.count = f.count;
    rf.radius = 0.5 * f.diameter;
    rf.population = f.population;
    rf.max_attempts = 10000;
    // The analytic vessel is as tall as the insertion region needs (nothing can leave it).
    if (!c.vessel_height_given) {
        for (auto& w : c.walls)
            if (w.name == "vessel_wall") w.z_max = std::max(w.z_max, rf.z_max + 0.03);
        for (auto& mc : c.meshes)
            if (mc.preset == "vessel")
                mc.vessel_height = std::max(mc.vessel_height, rf.z_max + 0.03 - mc.vessel_floor_z);
    }
}

bool module_preset(const std::string& preset) {
    return preset == "compressibility" || preset == "shear-cell" || preset == "wall-friction";
}

// A list of normal stresses [Pa], each in (0, 1e7].
std::vector<double> stress_list(const Section& s, const char* key, const std::vector<double>& def) {
    std::vector<double> v = s.number_list(key, def, Range::open_closed(0.0, 1e7));
    if (v.empty()) s.fail(key, "needs at least one normal stress (Pa, > 0)");
    return v;
}

// [program.heads], [program.servo] and the module's own table (docs/config.md "FT4 modules"):
// read only for a module preset, so that any other program has none of these keys (an unknown
// key there).
void read_module_keys(const Section& s, Config& c) {
    ProgramConfig& p = c.program;
    if (!module_preset(p.preset)) return;
    const double bore = c.vessel_diameter;
    const Section h = s.section("heads");
    HeadsConfig& hd = p.heads;
    auto diameter = [&](const char* key, double def) {
        const double d = h.number(key, def, Range::closed(0.0, 1.0), "m; 0 = from the bore");
        const double v = d > 0 ? d : def;
        if (bore > 0 && !(v < bore))
            h.fail(key, fmt::format("= {} m: a head must be narrower than the vessel bore {} m", v, bore));
        if (!(v > 0)) h.fail(key, fmt::format("= {} m: a head needs a diameter > 0 (m)", v));
        return v;
    };
    hd.piston_diameter = diameter("piston_diameter", bore - 0.5e-3);
    hd.piston_thickness = h.number("piston_thickness", 2e-3, Range::closed(1e-4, 0.1), "m");
    hd.material = h.string("material", "blade");
    if (p.preset == "shear-cell") {
        hd.shear_head_diameter = diameter("shear_head_diameter", bore - 1e-3);
        hd.shear_disc_thickness = h.number("shear_disc_thickness", 2e-3, Range::closed(1e-4, 0.1), "m");
        hd.vanes = static_cast<int>(h.integer("vanes", 18, Range::closed(1, 360), "radial vanes"));
        hd.vane_height = h.number("vane_height", hd.shear_head_diameter * 10.0 / 48.0, Range::closed(1e-5, 0.05), "m");
        hd.vane_thickness = h.number("vane_thickness", 0.5e-3, Range::closed(1e-5, 0.01), "m");
        const double r = 0.5 * hd.shear_head_diameter;
        hd.vane_inner_radius = h.number("vane_inner_radius", 0.0, Range::closed(0.0, 1.0), "m; 0 = R/8");
        if (hd.vane_inner_radius == 0) hd.vane_inner_radius = r / 8;
        if (!(hd.vane_inner_radius < 0.9 * r))
            h.fail("vane_inner_radius", fmt::format("= {} m: must be below 0.9 of the head radius {} m",
                                                    hd.vane_inner_radius, r));
        if (!(hd.vane_thickness < 0.5 * r))
            h.fail("vane_thickness", fmt::format("= {} m: must be below half the head radius {} m", hd.vane_thickness, r));
        if (hd.vanes > 1 && !(hd.vane_thickness < 2 * M_PI * hd.vane_inner_radius / hd.vanes))
            h.fail("vanes", fmt::format("= {}: vanes {} m thick do not fit side by side at vane_inner_radius = {} m",
                                        hd.vanes, hd.vane_thickness, hd.vane_inner_radius));
    }
    if (p.preset == "wall-friction") {
        hd.wall_head_diameter = diameter("wall_head_diameter", bore - 1e-3);
        hd.wall_head_thickness = h.number("wall_head_thickness", 2e-3, Range::closed(1e-4, 0.1), "m");
        hd.wall_material = h.string("wall_material", "blade");
    }
    const Section v = s.section("servo");
    ModuleServoConfig& sv = p.servo;
    sv.max_speed = v.number("max_speed", 0.02, Range::open_closed(0.0, 1.0), "m/s");
    sv.gain = v.number("gain", 1.0, Range::open_closed(0.0, 1e3), "proportional gain");
    sv.ramp_time = v.number("ramp_time", 0.05, Range::closed(0.0, 1e3), "s");
    sv.clearance = v.number("clearance", 5e-4, Range::closed(0.0, 0.1), "m above the bed top");
    sv.sample_interval = v.number("sample_interval", 1e-3, Range::open_closed(0.0, 10.0), "s");
    const Section hs = s.section("hold");
    HoldConfig& hl = p.hold;
    hl.steady_rate = hs.number("steady_rate", 2e-4, Range::positive(), "m/s");
    hl.steady_window = hs.number("steady_window", 0.02, Range::open_closed(0.0, 1e3), "s");
    hl.min_hold = hs.number("min_hold", 0.05, Range::closed(0.0, 1e4), "s");
    hl.max_hold = hs.number("max_hold", 1.0, Range::open_closed(0.0, 1e4), "s");
    hl.stress_tolerance = hs.number("stress_tolerance", 0.1, Range::open_closed(0.0, 1.0), "fraction of the target");
    if (hl.min_hold > hl.max_hold)
        hs.fail("min_hold", fmt::format("= {} s is above max_hold = {} s", hl.min_hold, hl.max_hold));
    if (!(hl.steady_window >= sv.sample_interval))
        hs.fail("steady_window", fmt::format("= {} s is shorter than program.servo.sample_interval = {} s",
                                             hl.steady_window, sv.sample_interval));
    if (p.preset == "compressibility") {
        const Section m = s.section("compressibility");
        p.compressibility.stresses = stress_list(m, "stresses", p.compressibility.stresses);
    }
    if (p.preset == "shear-cell") {
        const Section m = s.section("shear_cell");
        ShearCellConfig& k = p.shear_cell;
        k.pre_shear_stress = m.number("pre_shear_stress", 9000.0, Range::open_closed(0.0, 1e7), "Pa");
        k.stresses = stress_list(m, "stresses", k.stresses);
        for (std::size_t i = 0; i < k.stresses.size(); ++i)
            if (!(k.stresses[i] < k.pre_shear_stress))
                m.fail("stresses", fmt::format("[{}] = {} Pa: every shear stress must be below pre_shear_stress = {} Pa",
                                               i, k.stresses[i], k.pre_shear_stress));
        k.consolidate = m.boolean("consolidate", true);
        k.rotation_speed = m.number("rotation_speed", 0.5, Range::open_closed(0.0, 100.0), "rad/s");
        k.steady_window_deg = m.number("steady_window_deg", 4.0, Range::open_closed(0.0, 360.0), "deg");
        k.steady_tolerance = m.number("steady_tolerance", 0.05, Range::open_closed(0.0, 1.0), "-");
        k.min_angle_deg = m.number("min_angle_deg", 4.0, Range::closed(0.0, 3600.0), "deg");
        k.max_angle_deg = m.number("max_angle_deg", 30.0, Range::open_closed(0.0, 3600.0), "deg");
        k.relax_time = m.number("relax_time", 0.02, Range::closed(0.0, 1e3), "s");
        k.failure_drop = m.number("failure_drop", 0.05, Range::open(0.0, 1.0), "-");
        k.failure_window_deg = m.number("failure_window_deg", 1.0, Range::open_closed(0.0, 360.0), "deg");
        k.max_failure_angle_deg = m.number("max_failure_angle_deg", 15.0, Range::open_closed(0.0, 3600.0), "deg");
        k.bury = m.boolean("bury", true);
        k.bury_depth = m.number("bury_depth", p.heads.vane_height, Range::closed(0.0, 0.05), "m");
        k.bury_speed = m.number("bury_speed", 0.01, Range::open_closed(0.0, 1.0), "m/s");
        k.bury_max_stress = m.number("bury_max_stress", 3 * k.pre_shear_stress, Range::open_closed(0.0, 1e8), "Pa");
        k.bury_rotation_speed = m.number("bury_rotation_speed", k.rotation_speed, Range::closed(0.0, 100.0), "rad/s");
        if (k.min_angle_deg > k.max_angle_deg)
            m.fail("min_angle_deg", fmt::format("= {} deg is above max_angle_deg = {} deg", k.min_angle_deg,
                                                k.max_angle_deg));
        if (!(k.failure_window_deg < k.max_failure_angle_deg))
            m.fail("failure_window_deg", fmt::format("= {} deg must be below max_failure_angle_deg = {} deg",
                                                     k.failure_window_deg, k.max_failure_angle_deg));
        if (k.steady_window_deg > k.max_angle_deg)
            m.fail("steady_window_deg", fmt::format("= {} deg is above max_angle_deg = {} deg", k.steady_window_deg,
                                                    k.max_angle_deg));
    }
    if (p.preset == "wall-friction") {
        const Section m = s.section("wall_friction");
        WallFrictionConfig& k = p.wall_friction;
        k.stresses = stress_list(m, "stresses", k.stresses);
        k.consolidate = m.boolean("consolidate", true);
        k.rotation_speed = m.number("rotation_speed", 0.5, Range::open_closed(0.0, 100.0), "rad/s");
        k.slide_angle_deg = m.number("slide_angle_deg", 12.0, Range::open_closed(0.0, 3600.0), "deg");
        k.average_from_deg = m.number("average_from_deg", 6.0, Range::closed(0.0, 3600.0), "deg");
        if (!(k.average_from_deg < k.slide_angle_deg))
            m.fail("average_from_deg", fmt::format("= {} deg must be below slide_angle_deg = {} deg",
                                                   k.average_from_deg, k.slide_angle_deg));
    }
}

// The heads a module preset moves (parked above the vessel; the program places them), after
// [blade]: "piston" (compressibility; consolidation), "shear_head", "wall_head".
void add_module_heads(const Section& root, Config& c) {
    const ProgramConfig& p = c.program;
    if (!module_preset(p.preset)) return;
    const Section s = root.section("program").section("heads");
    auto known_material = [&](const std::string& n) {
        for (const auto& m : c.materials)
            if (m.name == n) return true;
        return false;
    };
    auto material_list = [&] {
        std::string list;
        for (const auto& m : c.materials) list += (list.empty() ? "" : ", ") + m.name;
        return list;
    };
    if (!known_material(p.heads.material))
        s.fail("material", fmt::format("= \"{}\": unknown material (defined: {})", p.heads.material, material_list()));
    auto add = [&](const char* name, const char* preset, double diameter, double thickness, const std::string& mat) {
        for (const auto& m : c.meshes)
            if (m.name == name)
                s.fail("material", fmt::format("program.preset = \"{}\" adds a mesh body named '{}', and a "
                                               "[[meshes]] entry has that name", p.preset, name));
        MeshConfig mc;
        mc.name = name;
        mc.preset = preset;
        mc.blade_diameter = diameter;
        mc.head_thickness = thickness;
        mc.material = mat;
        mc.position = {0, 0, 1.0};  // parked; the program places it
        // A servo body from the start (series.csv has its stress columns); the program parks it
        // and sets its drive when it presses the bed.
        mc.servo.enabled = true;
        mc.servo.stress = 1.0;
        mc.servo.area = M_PI * 0.25 * diameter * diameter;
        mc.servo.max_speed = p.servo.max_speed;
        mc.servo.gain = p.servo.gain;
        c.meshes.push_back(mc);
        return &c.meshes.back();
    };
    const bool piston = p.preset == "compressibility" || (p.preset == "shear-cell" && p.shear_cell.consolidate) ||
                        (p.preset == "wall-friction" && p.wall_friction.consolidate);
    if (piston) add("piston", "ft4-piston", p.heads.piston_diameter, p.heads.piston_thickness, p.heads.material);
    if (p.preset == "shear-cell") {
        MeshConfig* m = add("shear_head", "ft4-shear-head", p.heads.shear_head_diameter, p.heads.shear_disc_thickness,
                            p.heads.material);
        m->vanes = p.heads.vanes;
        m->vane_height = p.heads.vane_height;
        m->vane_thickness = p.heads.vane_thickness;
        m->vane_inner_radius = p.heads.vane_inner_radius;
    }
    if (p.preset == "wall-friction") {
        if (!known_material(p.heads.wall_material))
            s.fail("wall_material", fmt::format("= \"{}\": unknown material (defined: {}); the coupon's material is "
                                                "a [materials.NAME] table", p.heads.wall_material, material_list()));
        add("wall_head", "ft4-wall-head", p.heads.wall_head_diameter, p.heads.wall_head_thickness,
            p.heads.wall_material);
    }
}

ProgramStepKind step_kind(const Section& s) {
    const std::string k = s.choice("kind", "traverse",
                                   {"fill", "settle", "condition", "split", "test", "traverse", "pause"});
    if (k == "fill") return ProgramStepKind::fill;
    if (k == "settle") return ProgramStepKind::settle;
    if (k == "condition") return ProgramStepKind::condition;
    if (k == "split") return ProgramStepKind::split;
    if (k == "test") return ProgramStepKind::test;
    if (k == "pause") return ProgramStepKind::pause;
    return ProgramStepKind::traverse;
}

void read_program(const Section& root, Config& c, bool with_fill) {
    const Section s = root.section("program");
    ProgramConfig& p = c.program;
    p.preset = s.choice("preset", "none",
                        {"none", "paper", "stability-variable-flow-rate", "specific-energy", "custom",
                         "compressibility", "shear-cell", "wall-friction"});
    p.start_clearance = s.number("start_clearance", 0.002, Range::closed(0.0, 1.0), "m");
    p.stop_height = s.number("stop_height", 0.004, Range::closed(0.0, 10.0), "m above the floor");
    p.test_tip_speed = s.number("test_tip_speed", 0.1, plausible::tip_speed(), "m/s");
    p.test_helix_angle_deg = s.number("test_helix_angle_deg", -5.0, Range::open(-90, 90), "deg");
    p.up_helix_angle_deg = s.number("up_helix_angle_deg", 5.0, Range::open(-90, 90), "deg");
    p.conditioning_tip_speed = s.number("conditioning_tip_speed", 0.06, plausible::tip_speed(), "m/s");
    p.conditioning_helix_angle_deg =
        s.number("conditioning_helix_angle_deg", 5.0, Range::open(-90, 90), "deg");
    p.conditioning_cycles = static_cast<int>(s.integer("conditioning_cycles", 1, Range::closed(0, 100)));
    p.split_height = s.number("split_height", c.vessel_nominal_height, Range::closed(0.0, 10.0), "m");
    p.stability_tests = static_cast<int>(s.integer("stability_tests", 7, Range::closed(1, 100)));
    p.se_tests = static_cast<int>(s.integer("se_tests", 7, Range::closed(2, 100)));
    p.pause = s.number("pause", 0.0, plausible::time(), "s");
    p.row_spacing = s.number("row_spacing", 2.5e-4, Range::closed(1e-6, 0.01), "m of blade travel per CSV row");
    p.max_force = s.number("max_force", 50.0, Range::positive(), "N (instrument limit on the axial force)");
    p.max_torque = s.number("max_torque", 0.9, Range::positive(), "N m (instrument limit on the torque)");
    p.vfr_tip_speeds = s.number_list("vfr_tip_speeds", {0.1, 0.07, 0.04, 0.01}, plausible::tip_speed());
    for (double a : {p.test_helix_angle_deg, p.up_helix_angle_deg, p.conditioning_helix_angle_deg})
        if (a == 0.0) s.fail("test_helix_angle_deg", "helix angles must not be 0");
    for (const Section& st : s.array_of_tables("step")) {
        ProgramStepConfig ps;
        ps.kind = step_kind(st);
        ps.label = st.string("label", step_kind_name(ps.kind));
        ps.down = st.choice("direction", "down", {"down", "up"}) == "down";
        ps.tip_speed = st.number("tip_speed", ps.kind == ProgramStepKind::condition
                                                  ? p.conditioning_tip_speed : p.test_tip_speed,
                                 plausible::tip_speed(), "m/s");
        ps.helix_angle_deg = st.number("helix_angle_deg",
                                       ps.kind == ProgramStepKind::condition ? p.conditioning_helix_angle_deg
                                       : ps.down ? p.test_helix_angle_deg : p.up_helix_angle_deg,
                                       Range::open(-90, 90), "deg");
        if (ps.helix_angle_deg == 0.0) st.fail("helix_angle_deg", "must not be 0");
        ps.start_height = st.number("start_height", -1.0, plausible::coordinate(), "m; < 0 = automatic");
        ps.stop_height = st.number("stop_height", -1.0, plausible::coordinate(), "m; < 0 = automatic");
        ps.duration = st.number("duration", 0.0, plausible::time(), "s");
        ps.test_number = static_cast<int>(st.integer("test_number", 0, Range::closed(0, 1000)));
        ps.return_up = st.boolean("return_up", true);
        p.steps.push_back(ps);
    }
    if (!p.steps.empty() && p.preset != "custom")
        s.fail("step", "[[program.step]] needs preset = \"custom\"");
    if (p.preset != "none" && c.vessel_diameter <= 0)
        s.fail("preset", "an FT4 program needs a [vessel] (preset = \"ft4-25mm\" or \"ft4-50mm\")");
    read_module_keys(s, c);
    expand_program(p, with_fill);
}

void read_blade(const Section& root, Config& c) {
    const Section s = root.section("blade");
    const std::string def = c.program.preset != "none" ? "auto" : "none";
    std::string preset = s.choice("preset", def, {"none", "auto", "ft4-23.5mm", "ft4-48mm", "stl"});
    if (preset == "none") return;
    MeshConfig mc;
    mc.name = "blade";
    if (preset == "auto") preset = c.vessel_diameter > 0.03 ? "ft4-48mm" : "ft4-23.5mm";
    mc.preset = preset == "stl" ? "none" : preset;
    mc.stl = s.string("stl", "");
    if (preset == "stl" && mc.stl.empty()) s.fail("stl", "preset = \"stl\" needs stl = \"FILE.stl\"");
    if (preset != "stl" && !mc.stl.empty()) s.fail("stl", "an STL file needs preset = \"stl\"");
    mc.scale = s.number("scale", 1e-3, plausible::length_unit(), "STL length unit in m (default mm)");
    mc.blade_diameter = blade_diameter(s);
    mc.blade_count = static_cast<int>(s.integer("blades", 2, Range::closed(1, 12)));
    mc.material = s.string("material", "blade");
    mc.two_sided = s.boolean("two_sided", false);
    mc.position = {0, 0, 1.0};  // parked; the program places it
    for (const auto& m : c.meshes)
        if (m.name == "blade") s.fail("preset", "a [[meshes]] entry is already named 'blade'");
    c.meshes.push_back(mc);
}

void read_neighbor(const Section& s, NeighborConfig& n) {
    n.skin = s.number("skin", 0.0, Range::closed(0.0, 1.0), "Verlet skin in m; 0 = skin_fraction");
    n.skin_fraction = s.number("skin_fraction", 0.25, Range::open_closed(0.0, 10.0),
                               "skin as a fraction of the smallest radius");
    n.capacity_per_particle = static_cast<int>(
        s.integer("capacity_per_particle", 24, Range::closed(1, 10000), "neighbour capacity"));
    n.mesh_contacts_per_particle = static_cast<int>(s.integer(
        "mesh_contacts_per_particle", 8, Range::closed(1, 256), "mesh contacts per particle"));
    n.sort_interval = static_cast<int>(s.integer(
        "sort_interval", 1000, Range::closed(0, 1000000000), "steps between spatial re-sorts; 0 = off"));
}

void read_output(const Section& s, OutputConfig& o) {
    o.series_interval = s.number("series_interval", 0.0, plausible::time(), "s");
    o.vtk_interval = s.number("vtk_interval", 0.0, plausible::time(), "s; 0 = off");
    o.vtk_binary = s.boolean("vtk_binary", true);
    o.checkpoint_interval = s.number("checkpoint_interval", 0.0, plausible::time(),
                                     "s of simulated time; 0 = off");
    o.checkpoint_wall_interval = s.number("checkpoint_wall_interval", 600.0, Range::closed(0.0, 1e6),
                                          "s of wall time; 0 = off");
}

void read_checks(const Section& s, ChecksConfig& c) {
    c.max_initial_overlap = s.number("max_initial_overlap", 0.05, Range::closed(0.0, 1.0),
                                     "fraction of the smaller radius");
    c.max_overlap = s.number("max_overlap", 0.5, Range::open_closed(0.0, 2.0),
                             "fraction of the smaller radius");
    c.max_speed = s.number("max_speed", 100.0, Range::open_closed(0.0, 1e4), "m/s");
    c.domain_margin = s.number("domain_margin", 0.5, Range::closed(1e-6, 100.0), "m");
    c.allow_fast_blade = s.boolean("allow_fast_blade", false);
}

LoadedConfig read_all(toml::table& table, const std::string& name,
                      const std::vector<std::string>& overrides, bool from_bed) {
    for (const auto& o : overrides) apply_override(table, o);
    TomlReader reader(table, name);
    Section root = reader.root();
    LoadedConfig out;
    Config& c = out.config;
    c.source = name;
    read_run(root.section("run"), c.run);
    read_contact(root.section("contact"), c.contact);
    read_materials(root, c.materials);
    read_pairs(root, c.materials, c.contact.models, c.pairs, c.warnings);
    read_vessel(root, c);
    read_walls(root, c.walls);
    read_meshes(root, c.meshes);
    read_particles(root, c.particles);
    for (TemplateConfig& t : c.particles.templates) {
        const std::filesystem::path base = std::filesystem::path(name).parent_path();
        std::error_code ec;
        if (!t.file.empty() && std::filesystem::path(t.file).is_relative() && !base.empty() &&
            !std::filesystem::exists(t.file, ec))
            t.file = (base / t.file).string();
        if (!t.file.empty() && !std::filesystem::is_regular_file(t.file, ec))
            throw InputError(fmt::format("{}: {}.file = \"{}\": no such file (relative to the case file "
                                         "or the working directory)", name, t.where, t.file));
    }
    read_fill(root, c);
    if (!c.fill.enabled) apply_coarse_grain(c);
    read_program(root, c, !from_bed);
    read_blade(root, c);
    add_module_heads(root, c);
    read_neighbor(root.section("neighbor"), c.neighbor);
    read_output(root.section("output"), c.output);
    read_checks(root.section("checks"), c.checks);
    reader.check_unknown();
    out.resolved = reader.resolved();
    // Values derived from other keys, echoed so that the manifest shows what was used.
    for (const auto& w : c.walls)
        if (w.name == "vessel_wall") out.resolved["vessel"]["height"] = w.z_max - w.z_min;
    if (c.fill.enabled) out.resolved["particles"]["fill"]["resolved_count"] = c.fill.count;
    return out;
}

}  // namespace

LoadedConfig load_config_string(const std::string& toml_text, const std::string& name,
                                const std::vector<std::string>& overrides, bool from_bed) {
    toml::table table;
    try {
        table = toml::parse(toml_text, std::string_view(name));
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", name,
                                     e.source().begin.line, e.source().begin.column,
                                     e.description()));
    }
    return read_all(table, name, overrides, from_bed);
}

LoadedConfig load_config_file(const std::string& path, const std::vector<std::string>& overrides,
                              bool from_bed) {
    return load_config_string(read_input_file(path, "case file"), path, overrides, from_bed);
}

}  // namespace rheo
