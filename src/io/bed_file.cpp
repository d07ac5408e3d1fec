// bed_file.cpp: see bed_file.h.
#include "io/bed_file.h"

#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/csv.h"
#include "io/atomic_file.h"
#include "model/particle_sources.h"

namespace rheo {

void write_bed_file(const std::string& path, const Model& m, const State& s) {
    std::ostringstream os;
    const Clumps& c = s.clumps;
    const bool clumps = c.nb > 0;
    int free_spheres = 0;
    for (int i = 0; i < s.n; ++i) free_spheres += s.body[i] < 0;
    // The counts and units go to the sidecar (docs/outputs.md "Bed files"): the CSV is header and
    // rows only, as pandas and numpy read it with their defaults.
    nlohmann::ordered_json side = {{"format", kBedFormat}, {"version", 1}, {"spheres", free_spheres},
                                   {"clumps", c.nb}};
    nlohmann::ordered_json units = {{"id", ""},  {"x", "m"},      {"y", "m"},      {"z", "m"},
                                    {"radius", "m"}, {"material", ""}, {"vx", "m/s"}, {"vy", "m/s"},
                                    {"vz", "m/s"}, {"wx", "rad/s"}, {"wy", "rad/s"}, {"wz", "rad/s"}};
    if (clumps) {
        units["shape"] = "";
        units["shape_diameter"] = "m";
        for (const char* q : {"qw", "qx", "qy", "qz"}) units[q] = "";
        for (const char* l : {"lx", "ly", "lz"}) units[l] = "kg m^2/s";
    }
    side["units"] = units;
    os << "id,x,y,z,radius,material,vx,vy,vz,wx,wy,wz";
    if (clumps) os << ",shape,shape_diameter,qw,qx,qy,qz,lx,ly,lz";
    os << "\n";
    for (int i = 0; i < s.n; ++i) {
        if (s.body[i] >= 0) continue;
        os << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},"
                          "{:.17g},{:.17g}", s.id[i], s.x[i], s.y[i], s.z[i], s.radius[i],
                          csv_field(m.material_name[s.material[i]]), s.vx[i], s.vy[i], s.vz[i], s.wx[i],
                          s.wy[i], s.wz[i]);
        os << (clumps ? ",-,0,1,0,0,0,0,0,0\n" : "\n");
    }
    for (int b = 0; b < c.nb; ++b) {
        const ClumpShape& sh = m.clump_shapes[c.shape[b]];
        os << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},"
                          "{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
                          "{:.17g},{:.17g}\n",
                          c.id[b], c.x[b], c.y[b], c.z[b], 0.5 * sh.d_equivalent,
                          csv_field(m.material_name[c.material[b]]), c.vx[b], c.vy[b], c.vz[b], c.wx[b],
                          c.wy[b], c.wz[b], csv_field(sh.name), sh.nominal_diameter, c.qw[b], c.qx[b],
                          c.qy[b], c.qz[b], c.lx[b], c.ly[b], c.lz[b]);
    }
    // The sidecar first: a bed file on disk always has the counts it was written with.
    write_file_atomic(bed_sidecar_path(path), side.dump(2) + "\n");
    write_file_atomic(path, os.str());
}

ParticleSet particles_of(const State& s) {
    ParticleSet p;
    for (int i = 0; i < s.n; ++i)
        if (s.body[i] < 0)
            p.add({s.x[i], s.y[i], s.z[i]}, {s.vx[i], s.vy[i], s.vz[i]}, {s.wx[i], s.wy[i], s.wz[i]},
                  s.radius[i], s.material[i], s.id[i]);
    const Clumps& c = s.clumps;
    for (int b = 0; b < c.nb; ++b) {
        ClumpInit ci;
        ci.shape = c.shape[b];
        ci.position = {c.x[b], c.y[b], c.z[b]};
        ci.velocity = {c.vx[b], c.vy[b], c.vz[b]};
        ci.angular_velocity = {c.wx[b], c.wy[b], c.wz[b]};
        ci.orientation = {c.qw[b], c.qx[b], c.qy[b], c.qz[b]};
        ci.has_angular_momentum = true;
        ci.angular_momentum = {c.lx[b], c.ly[b], c.lz[b]};
        ci.material = c.material[b];
        ci.id = c.id[b];
        p.clumps.push_back(ci);
    }
    return p;
}

}  // namespace rheo
