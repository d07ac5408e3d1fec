// scenarios.cpp: see scenarios.h.
#include "support/scenarios.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <omp.h>

#include "core/rng.h"
#include "step/step.h"

namespace rheo::scenarios {

// ---------------------------------------------------------------- threads

OmpThreads::OmpThreads(int n) : saved_(omp_get_max_threads()) { omp_set_num_threads(n); }
OmpThreads::~OmpThreads() { omp_set_num_threads(saved_); }

// ---------------------------------------------------------------- TOML helpers

std::string num(double v) {
    if (!std::isfinite(v)) throw std::invalid_argument("scenarios::num: non-finite value");
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string vec(const Vec3& v) {
    // Built by appending (GCC 12 warns, -Wrestrict, on "literal" + std::string temporaries).
    std::string out("[");
    out += num(v.x);
    out += ", ";
    out += num(v.y);
    out += ", ";
    out += num(v.z);
    out += "]";
    return out;
}

Material rigid_wall_material(const std::string& name) { return {name, 1e30, 0.0, 1000.0}; }

std::string material_toml(const Material& m) {
    return "[materials." + m.name + "]\nyoungs_modulus = " + num(m.youngs) +
           "\npoisson_ratio = " + num(m.poisson) + "\ndensity = " + num(m.density) + "\n";
}

std::string pair_toml(const std::string& a, const std::string& b, double restitution,
                      double friction) {
    return "[pairs." + a + "-" + b + "]\nrestitution = " + num(restitution) +
           "\nfriction = " + num(friction) + "\n";
}

std::string run_toml(double dt, const Vec3& gravity) {
    return "[run]\ndt = " + num(dt) + "\nsteps = 1\ngravity = " + vec(gravity) + "\n";
}

std::string contact_toml(bool limit_force, bool tangential_damping) {
    return std::string("[contact]\nlimit_force = ") + (limit_force ? "true" : "false") +
           "\ntangential_damping = " + (tangential_damping ? "true" : "false") + "\n";
}

std::string plane_wall_toml(const Vec3& point, const Vec3& normal, const std::string& material) {
    return "[[walls]]\nkind = \"plane\"\npoint = " + vec(point) + "\nnormal = " + vec(normal) +
           "\nmaterial = \"" + material + "\"\n";
}

std::string sphere_toml(const Vec3& x, const Vec3& v, const Vec3& w, double radius,
                        const std::string& material) {
    return "[[particles.spheres]]\nposition = " + vec(x) + "\nvelocity = " + vec(v) +
           "\nangular_velocity = " + vec(w) + "\nradius = " + num(radius) + "\nmaterial = \"" +
           material + "\"\n";
}

// ---------------------------------------------------------------- Hertz closed forms

HertzPrediction hertz_prediction(double y_eff, double r_eff, double m_eff, double v) {
    HertzPrediction h;
    h.y_eff = y_eff;
    h.r_eff = r_eff;
    h.m_eff = m_eff;
    h.k = (4.0 / 3.0) * y_eff * std::sqrt(r_eff);
    h.max_overlap = std::pow(5.0 * m_eff * v * v / (4.0 * h.k), 0.4);
    h.peak_force = h.k * std::pow(h.max_overlap, 1.5);
    h.contact_time = 2.868 * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v), 0.2);
    return h;
}

double effective_modulus(const Material& a, const Material& b) {
    return 1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs + (1.0 - b.poisson * b.poisson) / b.youngs);
}

double sphere_mass(const Material& m, double radius) {
    return m.density * (4.0 / 3.0) * M_PI * radius * radius * radius;
}

// ---------------------------------------------------------------- impact scenarios

namespace {

// Linear root of the overlap between two samples (t0, d0) and (t1, d1) of opposite sign.
double crossing(double t0, double d0, double t1, double d1) {
    return t0 + (t1 - t0) * d0 / (d0 - d1);
}

// Steps `sim` through one impact. overlap(s) and normal_force(s) measure the contact;
// touching(s) tells whether the engine treated it as a contact in the last force pass.
template <class Overlap, class NormalForce, class Touching>
ImpactRecord record_impact(Simulation& sim, std::int64_t max_steps, Overlap overlap,
                           NormalForce normal_force, Touching touching) {
    ImpactRecord rec;
    State& s = sim.state;
    const Model& m = sim.model();
    double t_prev = s.time, d_prev = overlap(s);
    bool inside = d_prev > 0.0;
    double t_start = s.time;
    for (std::int64_t k = 0; k < max_steps; ++k) {
        step(m, s);
        ++rec.steps;
        if (s.diag.failed) throw std::runtime_error("impact scenario failed: " + s.diag.failure);
        const double d = overlap(s);
        if (touching(s)) ++rec.contact_steps;
        if (d > 0.0) {
            if (!inside) t_start = crossing(t_prev, d_prev, s.time, d);
            inside = true;
            rec.contact = true;
            rec.max_overlap = std::max(rec.max_overlap, d);
            rec.peak_force = std::max(rec.peak_force, normal_force(s));
        } else if (inside) {
            rec.contact_time = crossing(t_prev, d_prev, s.time, d) - t_start;
            rec.separated = true;
            break;
        }
        t_prev = s.time;
        d_prev = d;
    }
    // The step in which the overlap became negative already saw zero force in its second half
    // kick; two more free-flight steps make sure nothing acts any more.
    if (rec.separated) {
        for (int k = 0; k < 2; ++k) step(m, s);
        rec.steps += 2;
    }
    rec.v1 = {s.vx[0], s.vy[0], s.vz[0]};
    rec.w1 = {s.wx[0], s.wy[0], s.wz[0]};
    if (s.n > 1) {
        rec.v2 = {s.vx[1], s.vy[1], s.vz[1]};
        rec.w2 = {s.wx[1], s.wy[1], s.wz[1]};
    }
    return rec;
}

}  // namespace

ImpactRecord run_pair_impact(const PairImpact& c) {
    const double closing = c.v1.x - c.v2.x;
    if (!(closing > 0.0)) throw std::invalid_argument("run_pair_impact: the spheres do not approach");
    const double gap = c.gap >= 0.0 ? c.gap : 3.0 * closing * c.dt;
    std::string toml = run_toml(c.dt) + contact_toml(c.limit_force, c.tangential_damping) + material_toml(c.mat1);
    // Every pair of particle materials needs a table (no mixing); the self pairs of two
    // different materials never touch here and get the same coefficients.
    toml += pair_toml(c.mat1.name, c.mat2.name, c.restitution, c.friction);
    if (c.mat2.name != c.mat1.name) {
        toml += material_toml(c.mat2);
        toml += pair_toml(c.mat1.name, c.mat1.name, c.restitution, c.friction);
        toml += pair_toml(c.mat2.name, c.mat2.name, c.restitution, c.friction);
    }
    toml += sphere_toml({-c.r1 - 0.5 * gap, 0, 0}, c.v1, c.w1, c.r1, c.mat1.name);
    toml += sphere_toml({c.r2 + 0.5 * gap, 0, 0}, c.v2, c.w2, c.r2, c.mat2.name);
    Simulation sim = make_simulation_from_toml(toml);
    auto overlap = [](const State& s) {
        const double dx = s.x[0] - s.x[1], dy = s.y[0] - s.y[1], dz = s.z[0] - s.z[1];
        return s.radius[0] + s.radius[1] - std::sqrt(dx * dx + dy * dy + dz * dz);
    };
    auto normal_force = [](const State& s) {
        const Vec3 d{s.x[0] - s.x[1], s.y[0] - s.y[1], s.z[0] - s.z[1]};
        return dot(Vec3{s.fx[0], s.fy[0], s.fz[0]}, d / norm(d));
    };
    auto touching = [](const State& s) {
        for (std::int64_t k = s.nbr.start[0]; k < s.nbr.start[1]; ++k)
            if (s.nbr.j[k] == 1 && s.nbr.touching[k]) return true;
        return false;
    };
    return record_impact(sim, c.max_steps, overlap, normal_force, touching);
}

ImpactRecord run_wall_impact(const WallImpact& c) {
    if (!(c.velocity.z < 0.0)) throw std::invalid_argument("run_wall_impact: v.z must be < 0");
    const double gap = c.gap >= 0.0 ? c.gap : -3.0 * c.velocity.z * c.dt;
    std::string toml = run_toml(c.dt) + contact_toml(c.limit_force, c.tangential_damping) + material_toml(c.sphere) +
                       material_toml(c.wall) +
                       pair_toml(c.sphere.name, c.wall.name, c.restitution, c.friction) +
                       pair_toml(c.sphere.name, c.sphere.name, c.restitution, c.friction) +
                       plane_wall_toml({0, 0, 0}, {0, 0, 1}, c.wall.name) +
                       sphere_toml({0, 0, c.radius + gap}, c.velocity, c.spin, c.radius,
                                   c.sphere.name);
    Simulation sim = make_simulation_from_toml(toml);
    auto overlap = [](const State& s) { return s.radius[0] - s.z[0]; };
    auto normal_force = [](const State& s) { return s.fz[0]; };
    auto touching = [](const State& s) { return s.wall_touch[0] != 0; };
    return record_impact(sim, c.max_steps, overlap, normal_force, touching);
}

// ---------------------------------------------------------------- many-particle scenes

Scene random_packing(const PackingSpec& p) {
    Scene sc;
    Rng rng(p.seed);
    for (int k = 0; k < p.nz; ++k)
        for (int j = 0; j < p.ny; ++j)
            for (int i = 0; i < p.nx; ++i) {
                Vec3 x = p.origin + Vec3{i * p.spacing, j * p.spacing, k * p.spacing};
                x += p.jitter * Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
                sc.x.push_back(x);
                sc.r.push_back(p.r_mean * (1.0 + p.r_spread * rng.uniform(-1, 1)));
                sc.v.push_back(p.drift + p.v_rms * Vec3{rng.normal(), rng.normal(), rng.normal()});
                sc.w.push_back(p.w_rms * Vec3{rng.normal(), rng.normal(), rng.normal()});
            }
    return sc;
}

std::vector<Plane> box_walls(const Vec3& lo, const Vec3& hi) {
    return {{lo, {1, 0, 0}}, {hi, {-1, 0, 0}}, {lo, {0, 1, 0}},
            {hi, {0, -1, 0}}, {lo, {0, 0, 1}}, {hi, {0, 0, -1}}};
}

Vec3 Rotation::apply(const Vec3& a) const {
    return {m[0][0] * a.x + m[0][1] * a.y + m[0][2] * a.z,
            m[1][0] * a.x + m[1][1] * a.y + m[1][2] * a.z,
            m[2][0] * a.x + m[2][1] * a.y + m[2][2] * a.z};
}

Rotation rotation_about(const Vec3& axis, double angle) {
    const Vec3 k = normalized(axis);
    const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
    Rotation q;
    q.m[0][0] = c + t * k.x * k.x;
    q.m[0][1] = t * k.x * k.y - s * k.z;
    q.m[0][2] = t * k.x * k.z + s * k.y;
    q.m[1][0] = t * k.y * k.x + s * k.z;
    q.m[1][1] = c + t * k.y * k.y;
    q.m[1][2] = t * k.y * k.z - s * k.x;
    q.m[2][0] = t * k.z * k.x - s * k.y;
    q.m[2][1] = t * k.z * k.y + s * k.x;
    q.m[2][2] = c + t * k.z * k.z;
    return q;
}

Scene rotated(const Scene& s, const Rotation& q) {
    Scene out = s;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        out.x[i] = q.apply(s.x[i]);
        out.v[i] = q.apply(s.v[i]);
        out.w[i] = q.apply(s.w[i]);  // a proper rotation turns the pseudo-vector like a vector
    }
    for (std::size_t w = 0; w < s.walls.size(); ++w)
        out.walls[w] = {q.apply(s.walls[w].point), q.apply(s.walls[w].normal)};
    out.gravity = q.apply(s.gravity);
    return out;
}

std::string scene_toml(const Scene& s, const SceneMaterial& m) {
    std::string t = run_toml(m.dt, s.gravity) + contact_toml(m.limit_force) +
                    "tangential = \"" + m.tangential + "\"\n" + material_toml(m.grain) +
                    material_toml(m.wall) +
                    pair_toml(m.grain.name, m.grain.name, m.restitution, m.friction) +
                    pair_toml(m.grain.name, m.wall.name, m.restitution, m.friction);
    t += "[neighbor]\ncapacity_per_particle = " + std::to_string(m.capacity_per_particle) + "\n";
    if (m.skin > 0) t += "skin = " + num(m.skin) + "\n";
    if (m.sort_interval >= 0) t += "sort_interval = " + std::to_string(m.sort_interval) + "\n";
    t += "[checks]\nmax_initial_overlap = 0.3\n";
    for (const Plane& w : s.walls) t += plane_wall_toml(w.point, w.normal, m.wall.name);
    t.reserve(t.size() + 200 * s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i)
        t += sphere_toml(s.x[i], s.v[i], s.w[i], s.r[i], m.grain.name);
    return t;
}

Simulation make_scene(const Scene& s, const SceneMaterial& m) {
    return make_simulation_from_toml(scene_toml(s, m));
}

// ---------------------------------------------------------------- measurements

double hertz_potential_energy(const Simulation& sim) {
    const State& s = sim.state;
    const Model& m = sim.model();
    double e = 0.0;
    for (int i = 0; i < s.n; ++i) {
        for (int j = i + 1; j < s.n; ++j) {
            const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], dz = s.z[i] - s.z[j];
            const double d = s.radius[i] + s.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
            if (d <= 0.0) continue;
            const double r_eff = s.radius[i] * s.radius[j] / (s.radius[i] + s.radius[j]);
            e += (8.0 / 15.0) * m.pair(s.material[i], s.material[j]).y_eff * std::sqrt(r_eff) *
                 std::pow(d, 2.5);
        }
        for (const Wall& w : m.walls) {
            if (w.kind != WallKind::plane) continue;
            const double d = s.radius[i] - dot(Vec3{s.x[i], s.y[i], s.z[i]} - w.point, w.normal);
            if (d <= 0.0) continue;
            e += (8.0 / 15.0) * m.pair(s.material[i], w.material).y_eff *
                 std::sqrt(s.radius[i]) * std::pow(d, 2.5);
        }
    }
    return e;
}

std::vector<std::int64_t> touching_pairs_from_list(const State& s) {
    std::vector<std::int64_t> out;
    for (int i = 0; i < s.n; ++i)
        for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k)
            if (s.nbr.touching[k]) out.push_back(static_cast<std::int64_t>(i) * s.n + s.nbr.j[k]);
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::int64_t> touching_pairs_brute_force(const State& s) {
    std::vector<std::int64_t> out;
    for (int i = 0; i < s.n; ++i)
        for (int j = i + 1; j < s.n; ++j) {
            const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], dz = s.z[i] - s.z[j];
            const double d = s.radius[i] + s.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
            if (d > 0.0) out.push_back(static_cast<std::int64_t>(i) * s.n + j);
        }
    return out;
}

}  // namespace rheo::scenarios
