// vtk_series.h: the ParaView snapshot series of a run (docs/paraview.md): on each call of
// write(), one .vtp file per body in vtk/ (particles, clumps if any, each mesh body with its
// per-triangle loads) and the .pvd collections in the run directory rewritten to list every
// frame so far; the analytic walls (the vessel) once, as vtk/vessel_000000.vtp (walls_000000.vtp
// without a cylinder wall) listed by vessel.pvd (walls.pvd) at time 0: one frame, which ParaView
// shows at every time. Frame k of every body is
// NAME_<k, six digits>.vtp. The frame lists go into a run's checkpoint (save/load), so that a
// resumed run continues the series where the checkpoint was taken: frames written after it are
// written again, under the same names, and listed once.
// The buffers of the per-triangle loads and the contact counts are allocated at construction.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/binary_io.h"
#include "measure/triangle_loads.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

class VtkSeries {
public:
    using FrameList = std::vector<std::pair<double, std::string>>;

    // `dir`: the run directory (vtk/ is created in it).
    VtkSeries(const Model& m, std::string dir);

    // The walls' file and its .pvd (idempotent).
    void write_walls();
    // Frame frames() of every body of `s` at simulated time `time` [s].
    void write(const State& s, double time);
    std::size_t frames() const { return particles_.size(); }
    const std::string& walls_name() const { return walls_name_; }

    void save(ByteWriter& w) const;
    void load(ByteReader& r);

    // The lists as a plain run's checkpoint holds them (run/run_case.cpp): the particles' and
    // each mesh body's; restore() takes them back, the clumps' list made from the particles'
    // when the state has clumps (a plain run keeps its clumps).
    const FrameList& particle_frames() const { return particles_; }
    const FrameList& mesh_frames(std::size_t b) const { return meshes_[b]; }
    void restore(FrameList particles, std::vector<FrameList> meshes, bool clumps);

private:
    const Model& m_;
    std::string dir_;
    std::string walls_name_;  // "vessel", "walls", or empty (no walls)
    FrameList particles_, clumps_;
    std::vector<FrameList> meshes_;
    std::vector<TriangleLoads> loads_;  // (meshes)
    std::vector<int> contacts_;
};

}  // namespace rheo
