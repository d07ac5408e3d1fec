// mesh_body.cpp: see mesh_body.h.
#include "model/mesh_body.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "mesh/blade.h"
#include "mesh/ft4_heads.h"
#include "mesh/stl.h"
#include "mesh/vessel.h"

namespace rheo {

namespace {

// Largest distance of any vertex from the axis through the body origin.
double radius_about_axis(const TriangleMesh& mesh, const Vec3& axis) {
    double r = 0;
    for (const Vec3& v : mesh.vertices) r = std::max(r, norm(reject(v, axis)));
    return r;
}

Motion compile_motion(const MeshConfig& mc, double tip_radius, const std::string& where) {
    Motion m;
    m.origin0 = mc.position;
    const Vec3 axis = normalized(mc.axis);
    double t = 0.0;
    double height = dot(mc.position, axis);  // origin position along the axis
    for (std::size_t k = 0; k < mc.motion.size(); ++k) {
        const MotionSegmentConfig& c = mc.motion[k];
        MotionSegment s;
        s.label = c.label;
        double duration = c.duration;
        if (c.kind == MotionKind::move) {
            s.velocity = c.velocity;
            s.omega = c.angular_velocity;
        } else if (c.kind == MotionKind::helix) {
            if (!(tip_radius > 0))
                throw InputError(fmt::format("{}: meshes '{}' motion[{}]: a helix needs a body with "
                                             "a non-zero radius about its axis", where, mc.name, k));
            const double alpha = c.helix_angle_deg * M_PI / 180.0;
            const double v_ax = c.tip_speed * std::tan(std::fabs(alpha));
            const double dir = c.down ? -1.0 : 1.0;  // along the axis
            double distance = c.distance;
            if (c.has_to_height) {
                distance = (height - c.to_height) * (c.down ? 1.0 : -1.0);
                if (!(distance > 0))
                    throw InputError(fmt::format(
                        "{}: meshes '{}' motion[{}]: to_height = {} m is not {} the start height "
                        "{:.6g} m", where, mc.name, k, c.to_height, c.down ? "below" : "above", height));
            }
            if (distance > 0) duration = distance / v_ax;
            s.velocity = (dir * v_ax) * axis;
            const double sign_alpha = alpha > 0 ? 1.0 : -1.0;
            s.omega = sign_alpha * dir * c.tip_speed / tip_radius;
            s.helix = true;
            s.helix_angle_deg = c.helix_angle_deg;
            s.tip_speed = c.tip_speed;
            s.down = c.down;
        }
        s.t0 = t;
        s.t1 = t + duration;
        t = s.t1;
        height += duration * dot(s.velocity, axis);
        m.segments.push_back(s);
    }
    return m;
}

}  // namespace

MeshBody build_mesh_body(const MeshConfig& mc, int material, const std::string& case_dir,
                         const std::string& case_name, double coplanar_tolerance) {
    MeshBody b;
    b.name = mc.name;
    b.material = material;
    b.two_sided = mc.two_sided;
    if (mc.preset == "ft4-48mm" || mc.preset == "ft4-23.5mm") {
        BladeParams p = mc.preset == "ft4-48mm" ? ft4_blade_48mm() : ft4_blade_23_5mm();
        if (mc.blade_diameter > 0) p = scale_blade(p, mc.blade_diameter / p.diameter);
        p.blades = mc.blade_count;
        try {
            validate_blade(p);
        } catch (const std::exception& e) {
            throw InputError(fmt::format("{}: meshes '{}': {}", case_name, mc.name, e.what()));
        }
        b.mesh = generate_blade(p);
    } else if (mc.preset == "ft4-piston" || mc.preset == "ft4-wall-head" || mc.preset == "ft4-shear-head") {
        try {
            if (mc.preset == "ft4-shear-head") {
                ShearHeadParams p;
                p.diameter = mc.blade_diameter;
                p.disc_thickness = mc.head_thickness;
                p.vanes = mc.vanes;
                p.vane_height = mc.vane_height;
                p.vane_thickness = mc.vane_thickness;
                p.vane_inner_radius = mc.vane_inner_radius;
                b.mesh = generate_shear_head(p);
            } else {
                b.mesh = generate_disc_head(mc.blade_diameter, mc.head_thickness);
            }
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: meshes '{}': {}", case_name, mc.name, e.what()));
        }
    } else if (mc.preset == "vessel") {
        b.mesh = generate_vessel_mesh(mc.blade_diameter, mc.vessel_height, mc.vessel_floor_z);
    } else {
        std::filesystem::path path(mc.stl);
        std::error_code ec;  // names the file system rejects count as missing files
        if (path.is_relative() && !case_dir.empty() && !std::filesystem::exists(path, ec))
            path = std::filesystem::path(case_dir) / path;
        if (!std::filesystem::is_regular_file(path, ec))
            throw InputError(fmt::format("{}: meshes '{}': stl = \"{}\": no such file ({} relative to the "
                                         "case file or the working directory)", case_name, mc.name, mc.stl,
                                         path.string()));
        b.mesh = read_stl(path.string(), mc.scale);
    }
    b.topology = build_mesh_topology(b.mesh, coplanar_tolerance);
    b.grid = MeshGrid(b.mesh);
    b.box = bounding_box(b.mesh);
    b.tip_radius = radius_about_axis(b.mesh, normalized(mc.axis));
    b.axis = normalized(mc.axis);
    b.motion = compile_motion(mc, b.tip_radius, case_name);
    if (mc.servo.enabled) {
        ServoDrive& sv = b.motion.servo;
        sv.active = true;
        sv.axis = b.axis;
        sv.stress = mc.servo.stress;
        sv.area = mc.servo.area > 0 ? mc.servo.area : M_PI * b.tip_radius * b.tip_radius;
        if (!(sv.area > 0))
            throw InputError(fmt::format("{}: meshes '{}' servo: the body has no extent about its axis; give "
                                         "area (m^2, > 0)", case_name, mc.name));
        sv.max_speed = mc.servo.max_speed;
        sv.gain = mc.servo.gain;
        sv.ramp_time = mc.servo.ramp_time;
        sv.omega = mc.servo.omega;
        sv.origin = mc.position;
        b.moving = true;
    }
    b.profile = RadialProfile(b.mesh, b.axis, 5e-4);
    for (const auto& s : b.motion.segments)
        if (norm(s.velocity) > 0 || s.omega != 0) b.moving = true;
    return b;
}

}  // namespace rheo
