// compile.cpp: Config -> Model + initial particles. All derivation happens here, once:
// material indices, per-pair contact constants, time step, skin, checks of the initial state.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "config/range.h"
#include "contact/registry.h"
#include "core/error.h"
#include "model/model.h"
#include "model/clump_library.h"
#include "model/particle_sources.h"
#include "model/point_hash.h"

namespace rheo {

double rayleigh_time(double radius, double youngs, double poisson, double density) {
    const double shear = youngs / (2.0 * (1.0 + poisson));
    return M_PI * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

namespace {

}  // namespace

PairParams make_pair_params(const MaterialConfig& a, const MaterialConfig& b, const PairConfig& pc,
                            const ContactConfig& cc) {
    PairParams p;
    static_cast<PairKeys&>(p) = pc;  // every [pairs] key of the table (contact/models.h)
    const double na = a.poisson_ratio, nb = b.poisson_ratio;
    // Mixing of the elastic constants as LIGGGHTS (contact-models.md section 1.1).
    p.y_eff = 1.0 / ((1.0 - na * na) / a.youngs_modulus + (1.0 - nb * nb) / b.youngs_modulus);
    p.g_eff = 1.0 / (2.0 * (2.0 - na) * (1.0 + na) / a.youngs_modulus +
                     2.0 * (2.0 - nb) * (1.0 + nb) / b.youngs_modulus);
    const double le = std::log(pc.restitution);
    p.beta = le / std::sqrt(le * le + M_PI * M_PI);
    p.limit_force = cc.limit_force;
    p.tangential_damping = cc.tangential_damping;
    p.tangential_reduce = cc.tangential_reduce;
    return p;
}

namespace {

// Every sphere of the initial particles: the free spheres, then the clumps' members at their
// initial poses (the order make_state uses). body = clump index or -1.
struct SphereView {
    std::vector<Vec3> position;
    std::vector<double> radius;
    std::vector<int> material, body;
    std::vector<std::int64_t> id;  // particle id; for a member, its clump's id
    std::size_t size() const { return radius.size(); }
};

SphereView all_spheres(const Model& m, const ParticleSet& ps) {
    SphereView v;
    v.position = ps.position;
    v.radius = ps.radius;
    v.material = ps.material;
    v.id = ps.id;
    v.body.assign(ps.size(), -1);
    for (std::size_t b = 0; b < ps.clumps.size(); ++b) {
        const ClumpInit& c = ps.clumps[b];
        const ClumpShape& sh = m.clump_shapes[c.shape];
        const Quat q = normalized(c.orientation);
        for (std::size_t k = 0; k < sh.radii.size(); ++k) {
            v.position.push_back(c.position + rotate(q, sh.offsets[k]));
            v.radius.push_back(sh.radii[k]);
            v.material.push_back(c.material);
            v.body.push_back(static_cast<int>(b));
            v.id.push_back(c.id);
        }
    }
    return v;
}

// The domain: the box of the initial particles, walls and mesh bodies, grown by
// checks.domain_margin on every side.
void set_domain(const SphereView& ps, Model& m) {
    Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    auto add = [&](const Vec3& p, double r) {
        lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r), std::min(lo.z, p.z - r)};
        hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r), std::max(hi.z, p.z + r)};
    };
    for (std::size_t i = 0; i < ps.size(); ++i) add(ps.position[i], ps.radius[i]);
    for (const Wall& w : m.walls) {
        if (w.kind == WallKind::plane) {
            add(w.point, 0);
        } else {
            add({w.center_x, w.center_y, w.z_min}, w.radius);
            add({w.center_x, w.center_y, w.z_max}, w.radius);
        }
    }
    for (const MeshBody& b : m.meshes) {
        if (b.box.lo.x > b.box.hi.x) continue;  // empty mesh
        add(b.motion.origin0, std::max(norm(b.box.hi), norm(b.box.lo)));
    }
    if (!(lo.x <= hi.x)) lo = hi = Vec3{};
    const double g = m.checks.domain_margin;
    m.domain_lo = lo - Vec3{g, g, g};
    m.domain_hi = hi + Vec3{g, g, g};
}

// Deepest initial overlap between particles (not within one clump) and with walls; throws if
// beyond the allowed fraction of the smaller radius.
void check_initial_overlaps(const Config& config, const Model& m, const SphereView& ps) {
    const std::size_t n = ps.size();
    if (n == 0) return;
    const double frac = config.checks.max_initial_overlap;
    double rmax = 0;
    for (double r : ps.radius) rmax = std::max(rmax, r);
    PointHash grid(2.0 * rmax);
    for (std::size_t i = 0; i < n; ++i) grid.insert(ps.position[i], i);
    for (std::size_t i = 0; i < n; ++i) {
        grid.any_near(ps.position[i], [&](std::size_t j) {
            if (j <= i) return false;
            if (ps.body[i] >= 0 && ps.body[i] == ps.body[j]) return false;
            const double d = norm(ps.position[i] - ps.position[j]);
            const double ov = ps.radius[i] + ps.radius[j] - d;
            const double rmin = std::min(ps.radius[i], ps.radius[j]);
            if (ov > frac * rmin)
                throw InputError(fmt::format(
                    "{}: particles {} and {} start in deep overlap: {:.4g} m = "
                    "{:.3g} of the smaller radius (allowed: checks.max_initial_overlap"
                    " = {})", config.source, ps.id[i], ps.id[j], ov, ov / rmin, frac));
            return false;
        });
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (const Wall& w : m.walls) {
            double ov = 0;
            const Vec3& x = ps.position[i];
            if (w.kind == WallKind::plane) {
                ov = ps.radius[i] - dot(x - w.point, w.normal);
            } else if (x.z >= w.z_min && x.z <= w.z_max) {
                const double rho = std::hypot(x.x - w.center_x, x.y - w.center_y);
                ov = ps.radius[i] + rho - w.radius;
            }
            if (ov > frac * ps.radius[i])
                throw InputError(fmt::format(
                    "{}: particle {} at ({:.4g}, {:.4g}, {:.4g}) m starts {:.4g} m into wall '{}' "
                    "(allowed: checks.max_initial_overlap = {} of its radius)",
                    config.source, ps.id[i], x.x, x.y, x.z, ov, w.name, frac));
        }
    }
}

// Initial spins whose surface speed |w| R exceeds checks.max_speed (a sphere at 1e12 rad/s from a
// particle file): a warning each, for the first few.
void warn_fast_spins(const Config& config, const Model& m, const ParticleSet& ps,
                     std::vector<std::string>& warnings) {
    const double vmax = config.checks.max_speed;
    int found = 0;
    auto check = [&](const Vec3& w, double r, std::int64_t id, const char* what) {
        const double v = norm(w) * r;
        if (!(v > vmax)) return;
        if (++found <= 3)
            warnings.push_back(fmt::format(
                "{} {} starts spinning at {:.4g} rad/s: its surface speed {:.4g} m/s exceeds "
                "checks.max_speed = {} m/s (is the spin in rad/s?)", what, id, norm(w), v, vmax));
    };
    for (std::size_t i = 0; i < ps.size(); ++i) check(ps.angular_velocity[i], ps.radius[i], ps.id[i], "particle");
    for (const ClumpInit& c : ps.clumps)
        if (!c.has_angular_momentum)
            check(c.angular_velocity, m.clump_shapes[c.shape].bounding_radius, c.id, "clump");
    if (found > 3)
        warnings.push_back(fmt::format("{} more particles start spinning faster than checks.max_speed / "
                                       "radius", found - 3));
}

}  // namespace

// compile() below: the work, whose messages compile() makes name the case file.
static CompiledCase compile_case(const Config& config) {
    CompiledCase out;
    out.warnings = config.warnings;  // the reader's, then compile's own
    Model& m = out.model;

    // ---- materials
    m.n_materials = static_cast<int>(config.materials.size());
    std::map<std::string, int> mat_index;
    for (int i = 0; i < m.n_materials; ++i) {
        const auto& mc = config.materials[i];
        mat_index[mc.name] = i;
        m.material_name.push_back(mc.name);
        m.material_youngs.push_back(mc.youngs_modulus);
        m.material_poisson.push_back(mc.poisson_ratio);
        m.material_density.push_back(mc.density);
    }
    // A material by name, or by its index in the model's order (particle files may give either).
    MaterialLookup lookup = [&](const std::string& name, const std::string& where) {
        if (!name.empty() && name.size() < 10 && name.find_first_not_of("0123456789") == std::string::npos) {
            const int k = std::stoi(name);
            if (k >= m.n_materials)
                throw InputError(fmt::format("{}: {}: material index {} out of range 0..{}", config.source,
                                             where, k, m.n_materials - 1));
            return k;
        }
        auto it = mat_index.find(name);
        if (it == mat_index.end()) {
            std::string list;
            for (const auto& n : m.material_name) list += (list.empty() ? "" : ", ") + n;
            throw InputError(fmt::format("{}: {}: unknown material '{}' (defined: {})",
                                         config.source, where, name, list));
        }
        return it->second;
    };

    // ---- pairs
    m.pair_params.assign(m.n_materials * m.n_materials, PairParams{});
    m.pair_defined.assign(m.n_materials * m.n_materials, 0);
    for (const auto& pc : config.pairs) {
        const int a = lookup(pc.a, "pairs"), b = lookup(pc.b, "pairs");
        const PairParams p =
            make_pair_params(config.materials[a], config.materials[b], pc, config.contact);
        m.pair_params[a * m.n_materials + b] = p;
        m.pair_params[b * m.n_materials + a] = p;
        m.pair_defined[a * m.n_materials + b] = m.pair_defined[b * m.n_materials + a] = 1;
    }

    // ---- contact models
    m.models = config.contact.models;
    if (!has_kernels(m.models))
        throw InputError(fmt::format(
            "{}: [contact] tangential = \"{}\", cohesion = \"{}\", rolling = \"{}\": no kernel is "
            "registered for this combination in this build", config.source,
            contact_table().name_of(m.models, Family::tangential), contact_table().name_of(m.models, Family::cohesion),
            contact_table().name_of(m.models, Family::rolling)));
    m.history_stride = history_slots(m.models);
    m.history_mirror = history_mirror_signs(m.models);
    m.limit_force = config.contact.limit_force;

    // ---- walls
    for (const auto& wc : config.walls) {
        Wall w;
        w.name = wc.name;
        w.kind = wc.kind;
        w.material = lookup(wc.material, fmt::format("wall '{}'", wc.name));
        w.point = wc.point;
        w.normal = normalized(wc.normal);
        w.velocity = reject(wc.velocity, w.normal);
        w.center_x = wc.center_x;
        w.center_y = wc.center_y;
        w.radius = wc.radius;
        w.z_min = wc.z_min;
        w.z_max = wc.z_max;
        m.walls.push_back(w);
    }

    // ---- mesh bodies
    const std::string case_dir = std::filesystem::path(config.source).parent_path().string();
    for (const auto& mc : config.meshes) {
        for (const auto& other : m.meshes)
            if (other.name == mc.name)
                throw InputError(fmt::format("{}: two meshes are named '{}'", config.source, mc.name));
        const ContactConfig& cc = config.contact;
        MeshBody body = build_mesh_body(mc, lookup(mc.material, fmt::format("meshes '{}'", mc.name)), case_dir,
                                        config.source, cc.mesh_coplanar_tolerance);
        body.per_triangle = cc.mesh_liggghts_features;
        if (body.per_triangle) body.activity = build_feature_activity(body.mesh, body.topology, cc.mesh_coplanar_tolerance);
        body.rolling_relative = cc.mesh_rolling_relative;
        body.rolling_reaction = cc.mesh_rolling_reaction;
        m.meshes.push_back(std::move(body));
    }
    m.mesh_slots = config.neighbor.mesh_contacts_per_particle;

    // ---- particles
    m.clump_damping_mass = config.particles.clump_damping_mass == "member" ? ClumpDampingMass::member
                                                                           : ClumpDampingMass::body;
    ClumpLibrary library(config.particles, m.clump_shapes);
    build_particles(config, lookup, library, out.particles);
    const SphereView ps = all_spheres(m, out.particles);
    std::vector<char> used(m.n_materials, 0);
    double r_min = INFINITY, r_max = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.material[i] < 0 || ps.material[i] >= m.n_materials)
            throw InputError(fmt::format("{}: particle {}: material index {} out of range 0..{}",
                                         config.source, ps.id[i], ps.material[i], m.n_materials - 1));
        if (!(ps.radius[i] > 0))
            throw InputError(fmt::format("{}: particle {}: radius = {} m: must be > 0",
                                         config.source, ps.id[i], ps.radius[i]));
        used[ps.material[i]] = 1;
        r_min = std::min(r_min, ps.radius[i]);
        r_max = std::max(r_max, ps.radius[i]);
    }
    warn_fast_spins(config, m, out.particles, out.warnings);
    // Every pair that can touch must be defined: no mixing of e, mu, mu_r, k.
    for (int a = 0; a < m.n_materials; ++a) {
        if (!used[a]) continue;
        auto need = [&](int b, const std::string& why) {
            if (!m.pair_defined[a * m.n_materials + b])
                throw InputError(fmt::format(
                    "{}: no [pairs.{}-{}] table: {} (restitution and friction are given per pair, "
                    "never mixed)", config.source, m.material_name[a], m.material_name[b], why));
        };
        for (int b = 0; b < m.n_materials; ++b)
            if (used[b]) need(b, "both materials are particles");
        for (const Wall& w : m.walls) need(w.material, fmt::format("wall '{}' uses it", w.name));
        for (const MeshBody& b : m.meshes) need(b.material, fmt::format("mesh '{}' uses it", b.name));
    }

    // ---- time step
    m.rayleigh_time = INFINITY;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const int k = ps.material[i];
        m.rayleigh_time = std::min(m.rayleigh_time,
                                   rayleigh_time(ps.radius[i], m.material_youngs[k],
                                                 m.material_poisson[k], m.material_density[k]));
    }
    // The shear head's vanes must reach into the bed: with vanes under 2 particle diameters the
    // load rests on the vane tips and the head slides over the bed (docs/ft4.md 12.1).
    if (config.program.preset == "shear-cell" && config.fill.diameter > 0 &&
        config.program.heads.vane_height < 2 * config.fill.diameter)
        out.warnings.push_back(fmt::format(
            "program.heads.vane_height = {:.3g} mm is under 2 particle diameters ({:.3g} mm): the vanes hold "
            "one layer of particles, and the shear plane may form at the vane tips instead of in the bed "
            "(docs/ft4.md 12.1)", config.program.heads.vane_height * 1e3, 2 * config.fill.diameter * 1e3));
    if (config.run.dt > 0) {
        m.dt = config.run.dt;
        if (std::isfinite(m.rayleigh_time) && m.dt > 0.3 * m.rayleigh_time)
            out.warnings.push_back(fmt::format(
                "run.dt = {:.3g} s is {:.2f} of the Rayleigh time T_R = {:.3g} s (above 0.3: "
                "contacts may be under-resolved)", m.dt, m.dt / m.rayleigh_time, m.rayleigh_time));
    } else {
        if (!std::isfinite(m.rayleigh_time))
            throw InputError(fmt::format("{}: run.dt is required when the case has no particles",
                                         config.source));
        m.dt = config.run.rayleigh_fraction * m.rayleigh_time;
    }
    const double steps = config.run.steps > 0 ? static_cast<double>(config.run.steps)
                                              : std::ceil(config.run.duration / m.dt - 1e-9);
    if (!(steps <= kMaxRunSteps))
        throw InputError(fmt::format(
            "{}: {} asks for {:.4g} time steps of dt = {:.4g} s: at most {:.0e} (a run that long "
            "cannot finish)", config.source,
            config.run.steps > 0 ? fmt::format("run.steps = {}", config.run.steps)
                                 : fmt::format("run.duration = {} s", config.run.duration),
            steps, m.dt, kMaxRunSteps));
    m.steps = static_cast<std::int64_t>(steps);
    m.gravity = config.run.gravity;
    m.threads = config.run.threads;
    m.simd = config.run.simd;
    m.seed = config.run.seed;

    // ---- neighbour search
    m.skin = config.neighbor.skin > 0 ? config.neighbor.skin
                                      : config.neighbor.skin_fraction * (ps.size() ? r_min : 1e-3);
    m.interaction_range = 0;
    for (const auto& p : m.pair_params)
        m.interaction_range =
            std::max(m.interaction_range, interaction_range(m.models, p, r_max));
    m.capacity_per_particle = config.neighbor.capacity_per_particle;
    m.sort_interval = config.neighbor.sort_interval;
    m.checks = config.checks;
    set_domain(ps, m);
    m.output = config.output;

    check_initial_overlaps(config, m, ps);
    return out;
}

CompiledCase compile(const Config& config) {
    try {
        return compile_case(config);
    } catch (const InputError& e) {
        // Every message names the case file (some checks here name only the key or the particle).
        const std::string what = e.what();
        if (config.source.empty() || what.find(config.source) != std::string::npos) throw;
        throw InputError(fmt::format("{}: {}", config.source, what));
    }
}

}  // namespace rheo
