// read_population.cpp: see read_population.h.
#include "config/read_population.h"

#include <array>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "config/clump_templates.h"
#include "core/error.h"
#include "particles/coarse_grain.h"

namespace rheo {

namespace {

// Cut-off diameters of a size distribution: 0 (no lower cut) to 1 m.
const Range kCut = Range::closed(0.0, 1.0);
// A clump member's offset from the template origin: |x| <= 1 m per component.
const Range kOffset = Range::closed(-1.0, 1.0);

SizeDistribution read_size_table(const Section& t) {
    const std::string kind = t.choice("distribution", "mono", {"mono", "normal", "lognormal", "table"});
    const std::string where = t.path();
    const double inf = std::numeric_limits<double>::infinity();
    SizeDistribution d;
    if (kind == "mono") {
        d = SizeDistribution::monosized(
            t.required_number("diameter", plausible::diameter(), "particle diameter in m"));
    } else if (kind == "normal") {
        d = SizeDistribution::normal_distribution(
            t.required_number("mean", plausible::diameter(), "mean diameter in m before the cut-offs"),
            t.required_number("sigma", Range::closed(0.0, 1.0), "standard deviation in m before the cut-offs"),
            t.number("min", 0.0, kCut, "lower cut-off diameter in m"),
            t.number("max", inf, kCut, "upper cut-off diameter in m"));
    } else if (kind == "lognormal") {
        d = SizeDistribution::lognormal_distribution(
            t.required_number("median", plausible::diameter(), "median diameter in m before the cut-offs"),
            t.required_number("geometric_sigma", Range::closed(1.0, 100.0), "geometric standard deviation"),
            t.number("min", 0.0, kCut, "lower cut-off diameter in m"),
            t.number("max", inf, kCut, "upper cut-off diameter in m"));
    } else {
        const bool by_number = t.has("number_fractions"), by_mass = t.has("mass_fractions");
        if (by_number == by_mass)
            t.fail("number_fractions", "give exactly one of number_fractions or mass_fractions");
        if (!t.has("diameters")) t.fail("diameters", "is required: the table's diameters in m");
        std::vector<double> sizes = t.number_list("diameters", {}, plausible::diameter());
        std::vector<double> fr = t.number_list(by_number ? "number_fractions" : "mass_fractions", {},
                                               Range::closed(0.0, 1.0));
        d = SizeDistribution::table_distribution(
            sizes, fr, by_number ? SizeDistribution::Basis::number : SizeDistribution::Basis::mass);
    }
    try {
        d.validate(where);
    } catch (const InputError& e) {  // with the file and line of the table
        t.fail("distribution", e.what());
    }
    return d;
}

}  // namespace

PopulationConfig read_population(const Section& s, double mono_diameter, bool size_required) {
    PopulationConfig p;
    p.shape = s.string("shape", "sphere");
    const Section t = s.section("size");
    p.where = t.present() ? t.path() : s.path();
    if (t.present() && (mono_diameter > 0 || s.has("diameter") || s.has("radius")))
        t.fail("distribution", fmt::format("give the size once: a [{}] table or {}.diameter, not both",
                                           t.path(), s.path()));
    if (t.present()) {
        p.size = read_size_table(t);
    } else if (mono_diameter > 0) {
        p.size = SizeDistribution::monosized(mono_diameter);
    } else if (size_required) {
        s.fail("diameter", fmt::format("is required (m), or a [{}.size] table", s.path()));
    }
    if (p.shape != "sphere" && p.size.kind != SizeDistribution::Kind::mono)
        s.fail("shape", fmt::format("clumps (shape = \"{}\") are monosized: give one "
                                    "volume-equivalent diameter, not a distribution", p.shape));
    return p;
}

void read_clump_keys(const Section& s, ParticlesConfig& pc) {
    const auto tables = s.array_of_tables("templates");
    for (std::size_t k = 0; k < tables.size(); ++k) {
        const Section& t = tables[k];
        TemplateConfig tc;
        tc.where = fmt::format("{}.templates[{}]", s.path(), k);
        tc.name = t.string("name", "");
        if (tc.name.empty()) t.fail("name", "is required: the name clumps refer to");
        if (is_builtin_shape(tc.name))
            t.fail("name", fmt::format("\"{}\" is a built-in shape; choose another name", tc.name));
        for (const auto& other : pc.templates)
            if (other.name == tc.name) t.fail("name", fmt::format("two templates are named \"{}\"", tc.name));
        tc.file = t.string("file", "");
        tc.scale = t.number("scale", 1.0, plausible::length_unit(), "length unit of the members in m");
        tc.sphericity = t.number("sphericity", -1.0, Range::any(),
                                 "ideal-shape sphericity to report (0 < x <= 1)");
        if (t.has("sphericity") && !(tc.sphericity > 0 && tc.sphericity <= 1))
            t.fail("sphericity", fmt::format("{}: must be 0 < x <= 1", tc.sphericity));
        const bool lists = t.has("offsets") || t.has("radii");
        if (lists == !tc.file.empty())
            t.fail("offsets", "give the members as offsets = [[x, y, z], ...] with radii = [...], or "
                              "as file = \"members.csv\" (columns x,y,z,r), not both");
        if (lists) {
            if (!t.has("offsets")) t.fail("offsets", "is required with radii: [[x, y, z], ...] in m");
            if (!t.has("radii")) t.fail("radii", "is required with offsets: [r1, r2, ...] in m");
            for (const auto& row : t.number_rows("offsets", 3)) {
                tc.offsets.push_back(Vec3{row[0], row[1], row[2]} * tc.scale);
                const Vec3& o = tc.offsets.back();
                for (double x : {o.x, o.y, o.z})
                    if (!kOffset.contains(x))
                        t.fail("offsets", fmt::format("row {}: [{}, {}, {}] m (times scale): each component must be {} m",
                                                      tc.offsets.size(), o.x, o.y, o.z, kOffset.describe()));
            }
            for (double r : t.number_list("radii", {}, Range::any())) {
                tc.radii.push_back(r * tc.scale);
                if (!plausible::radius().contains(r * tc.scale))
                    t.fail("radii", fmt::format("element {}: {} m (times scale): a member radius must be {} m",
                                                tc.radii.size(), r * tc.scale, plausible::radius().describe()));
            }
            if (tc.offsets.size() != tc.radii.size())
                t.fail("radii", fmt::format("{} radii for {} offsets: give one radius per member",
                                            tc.radii.size(), tc.offsets.size()));
        }
        pc.templates.push_back(tc);
    }
    const auto clumps = s.array_of_tables("clumps");
    for (std::size_t k = 0; k < clumps.size(); ++k) {
        const Section& t = clumps[k];
        ClumpConfig cc;
        cc.where = fmt::format("{}.clumps[{}]", s.path(), k);
        cc.shape = t.string("shape", "");
        if (cc.shape.empty()) t.fail("shape", "is required: a built-in shape or a template name");
        cc.diameter = t.number("diameter", 0.0, Range::closed(0.0, plausible::diameter().hi.value()),
                               "volume-equivalent diameter in m; 0 = the template's own size");
        if (cc.diameter != 0.0 && !plausible::diameter().contains(cc.diameter))
            t.fail("diameter", fmt::format("= {}: must be 0 (the template's own size) or {} (m)", cc.diameter,
                                           plausible::diameter().describe()));
        cc.position = t.required_vec3("position", plausible::coordinate(), "m");
        cc.velocity = t.vec3("velocity", {0, 0, 0}, plausible::particle_speed(), "m/s");
        cc.angular_velocity = t.vec3("angular_velocity", {0, 0, 0}, plausible::particle_spin(), "rad/s");
        const auto q = t.number_list("orientation", {1, 0, 0, 0}, Range::any());
        if (q.size() != 4) t.fail("orientation", "must be a quaternion [w, x, y, z]");
        const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (!(len > 1e-12) || !std::isfinite(len))
            t.fail("orientation", "must be a non-zero quaternion [w, x, y, z]");
        cc.orientation = {q[0] / len, q[1] / len, q[2] / len, q[3] / len};
        cc.material = t.string("material", pc.material);
        pc.clumps.push_back(cc);
    }
    pc.clump_damping_mass = s.choice("clump_damping_mass", "body", {"body", "member"});
    const Section cg = s.section("coarse_grain");
    pc.coarse_grain.scale = cg.number("scale", 1.0, Range::closed(1.0, 1e3),
                                      "size factor of the coarse grains (1 = off)");
    pc.coarse_grain.cohesion = cg.choice("cohesion", "bond_number", {"bond_number", "stress"});
}

SizeDistribution scaled(const SizeDistribution& d, double f) {
    SizeDistribution o = d;
    o.diameter *= f;
    o.mean *= f;
    o.sigma *= f;
    o.median *= f;
    o.lower *= f;
    o.upper *= f;
    for (double& x : o.sizes) x *= f;
    return o;
}

namespace {
double max_diameter(const SizeDistribution& d) {
    using K = SizeDistribution::Kind;
    if (d.kind == K::mono) return d.diameter;
    if (d.kind == K::table) {
        double m = 0;
        for (double x : d.sizes) m = std::max(m, x);
        return m;
    }
    if (std::isfinite(d.upper)) return d.upper;
    // Unbounded above: 6 standard deviations (normal) or geometric sigmas (lognormal).
    if (d.kind == K::normal) return d.mean + 6 * d.sigma;
    return d.median * std::pow(d.geometric_sigma, 6.0);
}
}  // namespace

double population_mean_volume(const PopulationConfig& p, const ParticlesConfig& pc) {
    if (p.shape == "sphere") return M_PI / 6.0 * p.size.expected_moment(3);
    return resolve_template(p.shape, p.size.diameter, pc, p.where).volume;
}

double population_bounding_radius(const PopulationConfig& p, const ParticlesConfig& pc) {
    if (p.shape == "sphere") return 0.5 * max_diameter(p.size);
    return bounding_radius(resolve_template(p.shape, p.size.diameter, pc, p.where));
}

void apply_coarse_grain(Config& c) {
    const CoarseGrainConfig& cg = c.particles.coarse_grain;
    if (cg.scale == 1.0) return;
    GrainParameters g;
    g.diameter = 1.0;
    g.cohesion_energy_density = 1.0;
    const CoarseGrained r =
        coarse_grain(g, cg.scale, cg.cohesion == "stress" ? CohesionScaling::stress
                                                          : CohesionScaling::bond_number,
                     "particles.coarse_grain.scale");
    const double f = r.parameters.diameter, kf = r.parameters.cohesion_energy_density;
    for (PopulationConfig* p : {&c.fill.population, &c.particles.random.population})
        p->size = scaled(p->size, f);
    c.fill.diameter *= f;
    c.particles.random.radius *= f;
    for (PairConfig& pair : c.pairs)
        if (pair.a == c.particles.material || pair.b == c.particles.material)
            for (const PairKey& key : contact_table().keys)  // contact/models.h coarse_grain
                if (key.coarse_grain == CoarseGrainRule::cohesion) key.of(pair) *= kf;
}

}  // namespace rheo
