// vessel.h: the FT4 vessel as a triangle mesh (floor disc + inner cylinder wall), for cases that
// want the vessel as a mesh rather than the default analytic floor and cylinder ([vessel]
// mesh = true). Triangles face the inside (one-sided contacts from the particles' side). The wall
// is a polygon of `segments` flat facets whose mid-lines lie exactly at the bore radius (the
// vertices sit at R / cos(pi / segments)), so a particle touching a facet centre feels the same
// overlap as against the analytic cylinder.
#pragma once

#include "mesh/triangle_mesh.h"

namespace rheo {

TriangleMesh generate_vessel_mesh(double diameter, double height, double floor_z, int segments = 96);

}  // namespace rheo
