// vtk_writer.h: ParaView output. VTK XML PolyData files (.vtp), one per body and snapshot, and
// .pvd collections that list the snapshots with their times, so ParaView opens a run as a time
// series (docs/paraview.md). Binary arrays are base64-encoded raw little-endian with a UInt32
// byte-count header (VTK "binary" format, no compression); ASCII is available for debugging.
// Every file carries the field-data array TIME [s] when a time is given.
//
//   particles  one point and one vertex cell per sphere (so that ParaView's default Surface
//              representation shows them): radius, diameter, mass, velocity, speed,
//              angular_velocity, force, torque, material (with the field-data table
//              material_names), id, body (clump index, -1 for a free sphere), contacts;
//   clumps     one point and vertex per clump at its centre of mass: velocity, speed,
//              angular_velocity, orientation, principal axes, shape, material, id;
//   mesh body  its triangles at the body's pose (world coordinates), with the cell data force
//              (of the particles on the triangle), force_magnitude and contacts, and the field
//              data of the body's pose, velocity and total loads;
//   walls      the case's analytic walls as surfaces, written once: a cylinder as its side
//              (64 facets), a plane as a disc (the cylinder's radius, else 50 mm) around the
//              point nearest the cylinder's axis (else its own point).
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "measure/triangle_loads.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

// `materials`: the material names (Model::material_name) for the field-data table, or null;
// `time` [s]: the field-data TIME, none if NaN. `contacts`: scratch for the contact counts
// (resized when its size differs), or null.
void write_particles_vtp(const std::string& path, const State& s, bool binary,
                         const std::vector<std::string>* materials = nullptr, double time = NAN,
                         std::vector<int>* contacts = nullptr);

// Clump poses: one point per clump at its centre of mass, with velocity, angular velocity,
// orientation quaternion (w, x, y, z), its principal axes in the world (axis_1..3, for glyphs),
// shape index, material and id. Members are in the particle files (array "body").
void write_clumps_vtp(const std::string& path, const State& s, bool binary, double time = NAN);

// Mesh body `b` of the state at its current pose, with the per-triangle loads `loads`
// (triangle_loads of the same state), or without load arrays when null.
void write_mesh_vtp(const std::string& path, const MeshBody& body, const MeshBodyState& pose, bool binary,
                    const TriangleLoads* loads = nullptr, double time = NAN);

// The analytic walls of the model (Model::walls) as surfaces; false (nothing written) if the
// model has none.
bool write_walls_vtp(const std::string& path, const Model& m, bool binary);

// The collection: (time, file name relative to the .pvd) pairs.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace rheo
