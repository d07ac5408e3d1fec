// vtk_writer.h: ParaView output. One VTK XML PolyData file (.vtp) per snapshot with the particles
// as points, plus a .pvd collection that lists the snapshots with their times, so ParaView opens
// the run as a time series. Arrays: velocity, angular_velocity, force (vectors), radius,
// material, id. Binary arrays are base64-encoded raw little-endian with a UInt32 byte-count
// header (VTK "binary" format, no compression); ASCII is available for debugging.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "state/state.h"

namespace rheo {

void write_particles_vtp(const std::string& path, const State& s, bool binary);

// A mesh body at its current pose (world coordinates), triangles as polygons.
// Clump poses: one point per clump at its centre of mass, with velocity, angular velocity,
// orientation quaternion (w, x, y, z), its principal axes in the world (axis_1..3, for glyphs),
// shape index, material and id. Members are in the particle files (array "body").
void write_clumps_vtp(const std::string& path, const State& s, bool binary);

void write_mesh_vtp(const std::string& path, const MeshBody& body, const MeshBodyState& pose,
                    bool binary);

// The collection: (time, file name relative to the .pvd) pairs.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace rheo
