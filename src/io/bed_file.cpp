// bed_file.cpp: see bed_file.h.
#include "io/bed_file.h"

#include <sstream>

#include <fmt/format.h>

#include "io/atomic_file.h"

namespace rheo {

void write_bed_file(const std::string& path, const Model& m, const State& s) {
    std::ostringstream os;
    os << "# rheodem bed: " << s.n << " particles, SI units\n";
    os << "id,x,y,z,radius,material,vx,vy,vz,wx,wy,wz\n";
    for (int i = 0; i < s.n; ++i)
        os << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},"
                          "{:.17g},{:.17g}\n", s.id[i], s.x[i], s.y[i], s.z[i], s.radius[i],
                          m.material_name[s.material[i]], s.vx[i], s.vy[i], s.vz[i], s.wx[i],
                          s.wy[i], s.wz[i]);
    write_file_atomic(path, os.str());
}

ParticleSet particles_of(const State& s) {
    ParticleSet p;
    for (int i = 0; i < s.n; ++i)
        p.add({s.x[i], s.y[i], s.z[i]}, {s.vx[i], s.vy[i], s.vz[i]}, {s.wx[i], s.wy[i], s.wz[i]},
              s.radius[i], s.material[i], s.id[i]);
    return p;
}

}  // namespace rheo
