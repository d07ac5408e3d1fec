// overload.cpp: see overload.h.
#include "ft4/overload.h"

#include <cmath>

#include <fmt/format.h>

namespace rheo {

bool jam_of_failure(const Model& m, const State& s, int blade, TraverseOverload& jam) {
    if (blade < 0 || s.drives[blade].segments.empty()) return false;
    int i = 0;
    while (i < s.n && s.id[i] != s.diag.fail_particle) ++i;
    if (i == s.n) return false;
    const Vec3 p{s.x[i], s.y[i], s.z[i]};
    const double v = std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
    const bool finite = std::isfinite(p.x + p.y + p.z) && std::isfinite(v) &&
                        std::isfinite(s.wx[i] + s.wy[i] + s.wz[i]);
    const bool inside = p.x >= m.domain_lo.x && p.x <= m.domain_hi.x && p.y >= m.domain_lo.y &&
                        p.y <= m.domain_hi.y && p.z >= m.domain_lo.z && p.z <= m.domain_hi.z;
    const double pair = s.row_max_overlap[i], boundary = s.boundary_max_overlap[i];
    const double overlap = std::max(pair, boundary);
    if (!finite || !inside || v > m.checks.max_speed || !(overlap > m.checks.max_overlap)) return false;
    const MeshBody& body = m.meshes[blade];
    const MeshBodyState& b = s.bodies[blade];
    if (b.contacts == 0) return false;  // the blade is not pressing on the bed
    const MotionSegment& g = s.drives[blade].segments.front();
    if (v > 2 * std::hypot(g.tip_speed, norm(g.velocity))) return false;  // thrown, not held
    const double d = 2 * s.radius[i];
    if (std::hypot(p.x - b.origin.x, p.y - b.origin.y) > body.tip_radius + d) return false;
    if (p.z > b.origin.z + body.box.hi.z + d) return false;
    jam.particle = s.id[i];
    jam.position = p;
    jam.overlap = overlap;
    jam.speed = v;
    jam.radius = s.radius[i];
    jam.deepest = pair >= boundary ? "particle" : "boundary";
    jam.touches_blade = false;
    const MeshContacts& mc = s.mesh;
    for (int k = 0; k < mc.count[i]; ++k)
        if (mc.body[static_cast<std::size_t>(i) * mc.slots + k] == blade) jam.touches_blade = true;
    jam.step_force = b.f_axial;
    jam.step_torque = b.t_resist;
    jam.limit = m.checks.max_overlap;
    jam.message = s.diag.failure;
    return true;
}

nlohmann::ordered_json overload_json(const TraverseOverload& o, double floor_z) {
    nlohmann::ordered_json j = {{"kind", o.kind}, {"height_mm", o.height * 1e3}, {"force_N", o.force},
                                {"torque_mNm", o.torque * 1e3}};
    // What a person reads (the last comment line of traverse files before session 14).
    const std::string why =
        o.kind == "jam"
            ? fmt::format("the overlap guard tripped on particle {} ({:.3g} of its radius; {:.3f} mm from the axis, "
                          "{:.3f} mm above the floor)", o.particle, o.overlap,
                          std::hypot(o.position.x, o.position.y) * 1e3, (o.position.z - floor_z) * 1e3)
            : fmt::format("the mean {} of the row exceeds program.max_{} = {} {}", o.kind, o.kind, o.limit,
                          o.kind == "force" ? "N" : "N m");
    j["message"] = fmt::format("{}; the traverse stopped at tip height {:.4f} mm (force {:.6g} N, torque {:.6g} "
                               "mN m) and the program ended there", why, o.height * 1e3, o.force, o.torque * 1e3);
    if (o.kind == "force") j["limit_N"] = o.limit;
    if (o.kind == "torque") j["limit_mNm"] = o.limit * 1e3;
    if (o.kind == "jam")
        j["jam"] = {{"particle", o.particle},
                    {"position_mm", {o.position.x * 1e3, o.position.y * 1e3, (o.position.z - floor_z) * 1e3}},
                    {"axis_distance_mm", std::hypot(o.position.x, o.position.y) * 1e3},
                    {"radius_mm", o.radius * 1e3}, {"overlap_ratio", o.overlap},
                    {"max_overlap", o.limit}, {"speed_m_per_s", o.speed},
                    {"deepest_contact", o.deepest}, {"touches_blade", o.touches_blade},
                    {"step_force_N", o.step_force}, {"step_torque_mNm", o.step_torque * 1e3},
                    {"guard_message", o.message}};
    return j;
}

}  // namespace rheo
