// particle_sources.h: the initial particles of a case, from explicit lists, particle files and
// generators (lattice, random non-overlapping placement). Called by compile().
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "config/config.h"
#include "model/clump_library.h"
#include "model/model.h"

namespace rheo {

// Resolves a material name to its index; throws InputError naming `where` if unknown.
using MaterialLookup = std::function<int(const std::string& name, const std::string& where)>;

// Finds the compiled clump shape of a bed file row: (shape name, shape_diameter) -> index.
using ShapeLookup = std::function<int(const std::string& name, double diameter, const std::string& where)>;

// Appends every particle the case describes, in order: spheres, files, clumps, lattice, random.
// Random placement avoids all particles placed before it (clumps by their bounding sphere) and
// gives clumps uniformly random orientations. Uses config.run.seed. Clump shapes are compiled
// into `lib` on first use.
void build_particles(const Config& config, const MaterialLookup& lookup, ClumpLibrary& lib,
                     ParticleSet& out);

// The start of the line that declared a bed file's counts before session 14: "# rheodem bed: N
// spheres, M clumps" (read_particle_file still checks it in old beds).
inline constexpr const char* kBedDeclaration = "# rheodem bed:";

// A bed file's sidecar (io/bed_file.h writes it): "X.csv" -> "X.json" (else the path + ".json"),
// a JSON object with "format": kBedFormat and the counts "spheres" and "clumps".
inline constexpr const char* kBedFormat = "rheodem bed";
std::string bed_sidecar_path(const std::string& csv_path);

// The vessel a particle file's centres must lie in: within `radius` of the axis x = y = 0 (at any
// height: above the rim only inside the bore) and not below `floor_z`.
struct VesselBounds {
    double radius = 0;   // [m] bore radius
    double floor_z = 0;  // [m]
    double max_overlap = 0;  // fraction of a sphere's radius it may start into the wall or floor
};

// Reads a particle file (CSV or whitespace separated, '#' comments, a header naming the columns,
// fields in double quotes as RFC 4180 writes them (a quote inside doubled);
// docs/config.md "Particle files"). Strict: an unknown column, a unit other than those listed
// for the column, radius and diameter both, a row with another number of fields, an id that is
// not a unique integer >= 0 (also against the particles already in `out`), a value outside its
// plausible range (config/range.h) or a centre outside `vessel` is an InputError naming the
// file, the line and the id. Lengths without a unit are in units of `scale` m (a length column
// with a unit and scale != 1 is an error); velocities in m/s, angular velocities in rad/s.
// A bed sidecar next to the file (bed_sidecar_path, "format": "rheodem bed"; io/bed_file.h writes
// it) or a "# rheodem bed: N spheres, M clumps" line before the header (old beds) makes the
// counts binding: other counts, or a last row without its line end, mean a cut or edited
// file. With a `shape` column rows whose shape is not "-" are clumps, resolved by `shapes`
// (required then). Relative paths are resolved by the caller.
void read_particle_file(const std::string& path, double scale, const MaterialLookup& lookup,
                        int default_material, ParticleSet& out, const ShapeLookup& shapes = {},
                        const std::optional<VesselBounds>& vessel = std::nullopt);

}  // namespace rheo
