// test_vtk_output.cpp: the ParaView output (io/vtk_writer.h, io/vtk_series.h, docs/paraview.md).
// The per-triangle loads of a struck blade add up to the body's force; particle files have one
// vertex cell per sphere; the vessel is written as a surface; an FT4 program run writes a
// continuous series through its phases, and a killed and resumed one the same series as an
// uninterrupted run. The files are checked by parsing them with tests/check_vtk.py.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/run_directory.h"
#include "io/vtk_series.h"
#include "io/vtk_writer.h"
#include "measure/triangle_loads.h"
#include "run/simulation.h"
#include "step/step.h"
#include "support/files.h"
#include "support/ft4_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace rheo;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("vtk"); }

// tests/check_vtk.py on DIR with `args`; its output in *log.
int check_vtk(const fs::path& dir, const std::string& args, std::string* log) {
    return rheo::test::shell(fmt::format("/usr/bin/python3 {}/tests/check_vtk.py {} {}", RHEO_SOURCE_DIR,
                                         dir.string(), args),
                             dir.parent_path() / (dir.filename().string() + "_check.log"), log);
}

// The value of attribute `name` of the first element that has it, as in name="VALUE".
std::string attribute(const std::string& text, const std::string& name) {
    const std::string key = name + "=\"";
    const auto at = text.find(key);
    if (at == std::string::npos) return "";
    return text.substr(at + key.size(), text.find('"', at + key.size()) - at - key.size());
}

// Six spheres of 1 mm ahead of both arms of the 48 mm blade turning at 10 rad/s (no gravity).
std::string struck_blade_case() {
    const Simulation probe = make_simulation_from_toml(
        "[run]\ndt = 1e-5\nsteps = 1\n[[meshes]]\nname = \"b\"\npreset = \"ft4-48mm\"\n");
    std::string spheres;
    for (const double r : {0.012, 0.016, 0.020})
        for (const int side : {1, -1}) {
            // The plate's mid height at radius r on this arm.
            double zsum = 0;
            int zn = 0;
            for (const Vec3& v : probe.model().meshes[0].mesh.vertices)
                if (side * v.x > 0 && std::fabs(std::hypot(v.x, v.y) - r) < 0.0005) {
                    zsum += v.z;
                    ++zn;
                }
            const double ang = (side > 0 ? 0.0 : M_PI) + 15 * M_PI / 180;
            spheres += fmt::format("[[particles.spheres]]\nposition = [{}, {}, {}]\nradius = 0.001\n",
                                   r * std::cos(ang), r * std::sin(ang), zn ? zsum / zn : 0.0);
        }
    return "[run]\ndt = 2e-6\nsteps = 1\ngravity = [0, 0, 0]\n" + spheres +
           "[[meshes]]\nname = \"blade\"\npreset = \"ft4-48mm\"\n[[meshes.motion]]\nkind = \"move\"\n"
           "angular_velocity = 10.0\nduration = 1.0\n";
}

// Waits (up to 5 min) until DIR/checkpoint.json has steps_done >= `steps`; false if the process
// ended first.
bool wait_checkpoint(pid_t pid, const fs::path& dir, std::int64_t steps) {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::minutes(5)) {
        const json j = json::parse(slurp(dir / "checkpoint.json"), nullptr, false);
        if (!j.is_discarded() && j.contains("steps_done") && j["steps_done"].get<std::int64_t>() >= steps)
            return true;
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

// The small FT4 bed (300 spheres), filled, settled and traversed once from 1 mm above its top
// to 3 mm, with VTK snapshots every 0.02 s (1333 steps).
std::string program_case(const std::string& output) {
    return rheo::test::small_bed_case(
        "[output]\nvtk_interval = 0.02\n" + output +
        "[program]\npreset = \"custom\"\nstop_height = 0.003\nstart_clearance = 0.001\n" +
        rheo::test::kFillAndSettleSteps +
        "[[program.step]]\nkind = \"traverse\"\nlabel = \"test\"\ntest_number = 1\ndirection = \"down\"\n");
}

}  // namespace

// The loads of the particles on each triangle sum to the body's force, and their contact counts
// to its contacts, on every step in contact; the mesh file carries them per cell.
TEST(VtkWriter, TriangleForcesSumToTheBodyForce) {
    Simulation sim = make_simulation_from_toml(struck_blade_case());
    const MeshBody& body = sim.model().meshes[0];
    const std::size_t nt = body.mesh.triangles.size();
    TriangleLoads loads;
    const fs::path dir = root() / "blade_struck";
    fs::create_directories(dir / "vtk");
    VtkSeries::FrameList frames;
    int contact_steps = 0, max_triangles = 0;
    for (int k = 0; k < 40000 && contact_steps < 300; ++k) {
        step(sim.model(), sim.state);
        const MeshBodyState& bs = sim.state.bodies[0];
        if (bs.contacts == 0) continue;
        ++contact_steps;
        triangle_loads(sim.state, 0, nt, loads);
        Vec3 sum{}, abs_sum{};
        int contacts = 0, triangles = 0;
        for (std::size_t t = 0; t < nt; ++t) {
            sum += Vec3{loads.fx[t], loads.fy[t], loads.fz[t]};
            abs_sum += Vec3{std::fabs(loads.fx[t]), std::fabs(loads.fy[t]), std::fabs(loads.fz[t])};
            contacts += loads.contacts[t];
            triangles += loads.contacts[t] > 0;
        }
        const double scale = abs_sum.x + abs_sum.y + abs_sum.z;
        EXPECT_LT(norm(sum - bs.force), 1e-12 * scale) << "step " << k;
        EXPECT_EQ(contacts, bs.contacts);
        max_triangles = std::max(max_triangles, triangles);
        // Two frames of the file from steps with loads on two triangles or more.
        if (triangles >= 2 && frames.size() < 2) {
            const std::string name = fmt::format("vtk/blade_{:06d}.vtp", frames.size());
            write_mesh_vtp((dir / name).string(), body, bs, false, &loads, sim.state.time);
            frames.emplace_back(sim.state.time, name);
        }
    }
    ASSERT_GT(contact_steps, 10);
    EXPECT_GE(max_triangles, 2) << "the spheres hit more than one triangle at once";
    // The file: one polygon per triangle, the loads as cell data, the pose as field data;
    // check_vtk.py sums the cells' forces against the field data body_force.
    ASSERT_EQ(frames.size(), 2u);
    write_pvd((dir / "blade.pvd").string(), frames);
    const std::string text = slurp(dir / "vtk" / "blade_000000.vtp");
    EXPECT_EQ(attribute(text, "NumberOfPolys"), std::to_string(nt));
    for (const char* a : {"Name=\"force\"", "Name=\"force_magnitude\"", "Name=\"contacts\"", "Name=\"body_force\"",
                          "Name=\"origin\"", "Name=\"theta\"", "Name=\"TIME\""})
        EXPECT_NE(text.find(a), std::string::npos) << a;
    std::string log;
    EXPECT_EQ(check_vtk(dir, "--expect blade", &log), 0) << log;
}

// Particle files have one vertex cell per sphere and every per-particle array; the walls of the
// vessel preset become vessel.vtp (the cylinder's side and the floor disc); binary and ASCII
// files both parse.
TEST(VtkWriter, ParticlesWithVertexCellsAndTheVessel) {
    for (const bool binary : {true, false}) {
        const std::string out = binary ? "" : "[output]\nvtk_binary = false\n";
        Simulation sim = make_simulation_from_toml(
            rheo::test::ft4_case("dt = 1.5e-5\nsteps = 1\n",
                                 "[particles.fill]\ncount = 40\ndiameter = 0.002\n" + out));
        const fs::path dir = root() / (binary ? "series_binary" : "series_ascii");
        VtkSeries series(sim.model(), dir.string());
        series.write_walls();
        series.write(sim.state, 0.0);
        for (int k = 0; k < 20; ++k) step(sim.model(), sim.state);
        series.write(sim.state, sim.state.time);
        EXPECT_EQ(series.frames(), 2u);
        EXPECT_EQ(series.walls_name(), "vessel");
        const std::string p = slurp(dir / "vtk" / "particles_000001.vtp");
        EXPECT_EQ(attribute(p, "NumberOfPoints"), "40");
        EXPECT_EQ(attribute(p, "NumberOfVerts"), "40");
        for (const char* a : {"radius", "diameter", "mass", "velocity", "speed", "angular_velocity", "force",
                              "torque", "material", "id", "body", "contacts", "material_names"})
            EXPECT_NE(p.find(fmt::format("Name=\"{}\"", a)), std::string::npos) << a;
        const std::string v = slurp(dir / "vtk" / "vessel_000000.vtp");
        EXPECT_EQ(attribute(v, "NumberOfPolys"), "65") << "64 facets of the side and the floor disc";
        std::string log;
        EXPECT_EQ(check_vtk(dir, "--expect particles --expect vessel", &log), 0) << log;
        // Every file is one --overwrite removes (io/run_directory.h).
        const std::vector<std::string> entries = directory_entries(dir.string());
        for (const std::string& e : entries)
            if (e != "vtk") {  // (vtk/ itself goes when empty)
                EXPECT_TRUE(is_run_output(e, entries)) << e;
            }
    }
}

// An FT4 program run writes snapshots every output.vtk_interval through the fill, the settle and
// the test traverse, at the times of series.csv (one clock across the phases, the bed reload
// included), with the blade's loads while it is in the powder.
TEST(VtkProgram, SnapshotsThroughEveryPhase) {
    std::string log;
    ASSERT_EQ(rheo::test::run_case_cli(root(), "program", program_case(""), "-q", &log), 0) << log;
    const fs::path d = root() / "program";
    ASSERT_EQ(check_vtk(d, "--expect particles --expect blade --expect vessel", &log), 0) << log;
    // scripts/paraview_state.py opens every series as docs/paraview.md says (against a stand-in for
    // ParaView's Python module: ParaView is not installed here).
    EXPECT_EQ(rheo::test::shell(fmt::format("/usr/bin/python3 {0}/tests/check_paraview_state.py "
                                            "{0}/scripts/paraview_state.py {1}", RHEO_SOURCE_DIR, d.string()),
                                root() / "state_check.log", &log), 0) << log;
    const json summary = json::parse(slurp(d / "summary.json"));
    const double settle = summary["settle"]["time_s"].get<double>();
    const double end = settle + summary["traverses"][0]["duration_s"].get<double>();
    const std::string pvd = slurp(d / "particles.pvd");
    // Frames at 0, 0.02 s, ... to the end of the program: every phase is in the series.
    int frames = 0;
    double last = -1;
    for (std::size_t at = 0; (at = pvd.find("timestep=\"", at)) != std::string::npos; ++frames) {
        at += 10;
        const double t = std::stod(pvd.substr(at));
        EXPECT_NEAR(t, frames * 1333 * 1.5e-5, 1e-9) << "frame " << frames;  // llround(0.02 / dt) steps
        last = t;
    }
    EXPECT_GT(last, settle) << "frames after the settle";
    EXPECT_GT(last + 0.02, end);
    EXPECT_EQ(frames, summary["steps"].get<int>() / 1333 + 1);
    // While the blade is in the bed its triangles carry loads.
    bool loaded = false;
    for (int k = 0; k < frames; ++k) {
        const std::string b = slurp(d / "vtk" / fmt::format("blade_{:06d}.vtp", k));
        loaded = loaded || b.find("Name=\"body_contacts\" NumberOfComponents=\"1\" NumberOfTuples=\"1\" "
                                  "format=\"ascii\">\n          0\n") == std::string::npos;
    }
    EXPECT_TRUE(loaded);
}

// A program killed after a checkpoint and resumed writes the same series as one run without a
// stop: the same .pvd files (no frame listed twice) and the same frames, byte for byte.
TEST(VtkProgram, KilledAndResumedSeriesEqualsUninterrupted) {
    const std::string text = program_case("checkpoint_interval = 0.06\n");
    const fs::path c = root() / "resumed.toml";
    std::ofstream(c) << text;
    std::string log;
    ASSERT_EQ(rheo::test::run_case_cli(root(), "uninterrupted", text, "-q", &log), 0) << log;
    const fs::path d = root() / "resumed";
    const pid_t pid = rheo::test::spawn_cli("run " + c.string() + " -o " + d.string() + " -q", root() / "resumed.log");
    // Killed after the checkpoint at step 4000 (0.06 s) once frame 4 (step 5332) is listed: the
    // resumed run writes that frame again, under the same name, and lists it once.
    ASSERT_TRUE(wait_checkpoint(pid, d, 4000)) << slurp(root() / "resumed.log");
    for (int k = 0; k < 30000 && slurp(d / "particles.pvd").find("particles_000004") == std::string::npos; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(pid, SIGKILL);
    ASSERT_EQ(rheo::test::wait_exit(pid), -SIGKILL);
    const std::int64_t at = json::parse(slurp(d / "checkpoint.json"))["steps_done"].get<std::int64_t>();
    const std::string listed = slurp(d / "particles.pvd");
    EXPECT_NE(listed.find(fmt::format("particles_{:06d}", at / 1333 + 1)), std::string::npos)
        << "a frame after the checkpoint at step " << at << " was listed before the kill";
    ASSERT_EQ(rheo::test::shell(std::string(RHEODEM_EXE) + " run --resume " + d.string() + " -q",
                                root() / "resume.log", &log), 0) << log;
    const fs::path ref = root() / "uninterrupted";
    for (const char* f : {"particles.pvd", "blade.pvd", "vessel.pvd", "series.csv"})
        EXPECT_EQ(slurp(d / f), slurp(ref / f)) << f;
    int frames = 0;
    for (const auto& e : fs::directory_iterator(ref / "vtk")) {
        ++frames;
        EXPECT_EQ(slurp(d / "vtk" / e.path().filename()), slurp(e.path())) << e.path().filename();
    }
    EXPECT_GT(frames, 10);
    EXPECT_EQ(check_vtk(d, "--expect particles --expect blade", &log), 0) << log;
}
