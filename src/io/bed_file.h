// bed_file.h: a prepared bed as a particle file (the engine's CSV particle format, with every
// value printed to 17 significant digits so it reads back bit-identical). `rheodem run
// --from-bed FILE` and [[particles.files]] read it; another DEM code's bed can be given the same
// way.
#pragma once

#include <string>

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// An RFC 4180 CSV (core/csv.h): the header line, then one row per sphere or clump, no comment
// lines. Written with its sidecar bed_sidecar_path(path) (bed_settled.csv -> bed_settled.json):
// {"format": "rheodem bed", "version": 1, "spheres": N, "clumps": M, "units": {column: unit}};
// the reader holds the file to these counts (and to a line end after the last row), so a bed cut
// short is refused, not run. (Beds before session 14 declared the counts in a first line
// "# rheodem bed: N spheres, M clumps, SI units", which the reader still accepts.)
// Columns: id,x,y,z,radius,material,vx,vy,vz,wx,wy,wz (SI; material by name). A bed with clumps
// adds shape,shape_diameter,qw,qx,qy,qz,lx,ly,lz: free spheres have shape "-"; a clump row gives
// its centre of mass, radius = half its volume-equivalent diameter, velocity, angular velocity,
// shape name and the diameter the case gave it (together they find the compiled shape), its
// orientation quaternion and angular momentum (which the reload uses, for bit-identity).
void write_bed_file(const std::string& path, const Model& m, const State& s);

// The particles of the state as a ParticleSet: free spheres (same order) and clumps (with their
// angular momentum, so make_state continues them bit-identically).
ParticleSet particles_of(const State& s);

}  // namespace rheo
