// vtk_series.cpp: see vtk_series.h.
#include "io/vtk_series.h"

#include <filesystem>

#include <fmt/format.h>

#include "io/vtk_writer.h"

namespace rheo {

namespace fs = std::filesystem;

VtkSeries::VtkSeries(const Model& m, std::string dir)
    : m_(m), dir_(std::move(dir)), meshes_(m.meshes.size()), loads_(m.meshes.size()) {
    if (!m.walls.empty()) {
        walls_name_ = "walls";
        for (const Wall& w : m.walls)
            if (w.kind == WallKind::cylinder) walls_name_ = "vessel";
        for (bool clash = true; clash;) {  // a mesh body of that name keeps it
            clash = false;
            for (const MeshBody& b : m.meshes)
                if (b.name == walls_name_) clash = true;
            if (clash) walls_name_ += "_walls";
        }
    }
    for (std::size_t b = 0; b < m.meshes.size(); ++b) {
        const std::size_t nt = m.meshes[b].mesh.triangles.size();
        for (auto* v : {&loads_[b].fx, &loads_[b].fy, &loads_[b].fz}) v->assign(nt, 0.0);
        loads_[b].contacts.assign(nt, 0);
    }
    fs::create_directories(fs::path(dir_) / "vtk");
}

void VtkSeries::write_walls() {
    if (walls_name_.empty()) return;
    const fs::path dir(dir_);
    const std::string name = "vtk/" + walls_name_ + "_000000.vtp";  // one frame, named as frames are
    write_walls_vtp((dir / name).string(), m_, m_.output.vtk_binary);
    write_pvd((dir / (walls_name_ + ".pvd")).string(), {{0.0, name}});
}

void VtkSeries::write(const State& s, double time) {
    const fs::path dir(dir_);
    const bool binary = m_.output.vtk_binary;
    const std::size_t k = particles_.size();
    const std::string name = fmt::format("vtk/particles_{:06d}.vtp", k);
    write_particles_vtp((dir / name).string(), s, binary, &m_.material_name, time, &contacts_);
    particles_.emplace_back(time, name);
    write_pvd((dir / "particles.pvd").string(), particles_);
    if (s.clumps.nb > 0) {
        const std::string cname = fmt::format("vtk/clumps_{:06d}.vtp", k);
        write_clumps_vtp((dir / cname).string(), s, binary, time);
        clumps_.emplace_back(time, cname);
        write_pvd((dir / "clumps.pvd").string(), clumps_);
    }
    for (std::size_t b = 0; b < m_.meshes.size(); ++b) {
        const MeshBody& body = m_.meshes[b];
        const std::string mname = fmt::format("vtk/{}_{:06d}.vtp", body.name, k);
        triangle_loads(s, static_cast<int>(b), body.mesh.triangles.size(), loads_[b]);
        write_mesh_vtp((dir / mname).string(), body, s.bodies[b], binary, &loads_[b], time);
        meshes_[b].emplace_back(time, mname);
        write_pvd((dir / (body.name + ".pvd")).string(), meshes_[b]);
    }
}

void VtkSeries::restore(FrameList particles, std::vector<FrameList> meshes, bool clumps) {
    particles_ = std::move(particles);
    if (meshes.size() == meshes_.size()) meshes_ = std::move(meshes);
    clumps_.clear();
    if (clumps)
        for (const auto& [t, name] : particles_)
            clumps_.emplace_back(t, fmt::format("vtk/clumps_{}", name.substr(name.find('_') + 1)));
}

namespace {

void save_list(ByteWriter& w, const VtkSeries::FrameList& f) {
    w("vtk.frames", static_cast<int>(f.size()));
    for (const auto& [t, name] : f) {
        w("vtk.time", t);
        w("vtk.file", name);
    }
}

void load_list(ByteReader& r, VtkSeries::FrameList& f) {
    int n = 0;
    r("vtk.frames", n);
    if (n < 0 || n > 10000000) r.fail(fmt::format("vtk.frames = {} is out of range", n));
    f.assign(n, {});
    for (auto& [t, name] : f) {
        r("vtk.time", t);
        r("vtk.file", name);
    }
}

}  // namespace

void VtkSeries::save(ByteWriter& w) const {
    w("vtk.bodies", static_cast<int>(meshes_.size()));
    save_list(w, particles_);
    save_list(w, clumps_);
    for (const auto& f : meshes_) save_list(w, f);
}

void VtkSeries::load(ByteReader& r) {
    int bodies = 0;
    r("vtk.bodies", bodies);
    if (bodies != static_cast<int>(meshes_.size()))
        r.fail(fmt::format("vtk.bodies = {}, the case has {} mesh bodies", bodies, meshes_.size()));
    load_list(r, particles_);
    load_list(r, clumps_);
    for (auto& f : meshes_) load_list(r, f);
}

}  // namespace rheo
