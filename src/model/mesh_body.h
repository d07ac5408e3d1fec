// mesh_body.h: a rigid triangle-mesh body with prescribed motion (the FT4 blade, a mesh vessel,
// any STL). The triangles are stored once in the body frame with their topology (for contact
// de-duplication) and a uniform grid (broad phase); the pose at time t comes from the body's
// drive in the State (State::drives), which starts as the case's `motion`.
#pragma once

#include <string>

#include "config/config.h"
#include "mesh/liggghts_features.h"
#include "mesh/mesh_grid.h"
#include "mesh/radial_profile.h"
#include "mesh/mesh_topology.h"
#include "mesh/triangle_mesh.h"
#include "model/motion.h"

namespace rheo {

struct MeshBody {
    std::string name;
    int material = 0;
    TriangleMesh mesh;        // body frame [m]; world = origin + R(theta) * body
    MeshTopology topology;
    MeshGrid grid;
    MeshAabb box;             // body-frame bounding box of the triangles
    RadialProfile profile;    // axial slabs' largest radius about the motion axis (cull)
    Vec3 axis{0, 0, 1};       // unit rotation axis through the origin (world)
    Motion motion;            // as the case prescribes it: the body's initial drive (State::drives)
    double tip_radius = 0;    // [m] largest distance of a vertex from the axis (helix R)
    bool two_sided = false;
    bool moving = false;      // any segment of the case's motion with non-zero velocity
    // Contact semantics ([contact] mesh_*, docs/config.md): LIGGGHTS's per-triangle rule with its
    // active edges and corners (`activity`, built only then) instead of sphere_mesh_contact.h's;
    // the rolling rate relative to the body's spin or the particle's own; the rolling couple's
    // reaction in the body torque or not.
    bool per_triangle = false;
    FeatureActivity activity;
    bool rolling_relative = true;
    bool rolling_reaction = true;
};

// Builds the body from its case entry: preset or STL (relative paths resolved against
// `case_dir`), motion timeline compiled from the segments. Throws InputError.
// `coplanar_tolerance`: [contact] mesh_coplanar_tolerance (mesh/mesh_topology.h).
MeshBody build_mesh_body(const MeshConfig& mc, int material, const std::string& case_dir,
                         const std::string& case_name, double coplanar_tolerance = kCoplanarTolerance);

}  // namespace rheo
