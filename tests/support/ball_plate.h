// ball_plate.h: the ball/plate set-up of the engine-level cohesion and rolling tests
// (test_cohesion_engine.cpp, test_rolling_engine.cpp): spheres of R = 5 mm, rho = 2500 kg/m^3,
// E = 10 MPa, nu = 0.25 on a plate of the same material (Y* = 5.33 MPa), dt = 2e-5 s; the case
// text from a Case, the engine on one thread, and the "ENGINE | ..." and "TIME | ..." lines that
// docs/physics-cohesion-rolling.md collects.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "run/simulation.h"
#include "step/step.h"

namespace rheo::test::ball_plate {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
constexpr double kRadius = 5e-3;
constexpr double kYoung = 1e7;
constexpr double kPoisson = 0.25;
constexpr double kDensity = 2500.0;
constexpr double kDt = 2e-5;

// Y* of two identical materials: E / (2 (1 - nu^2)).
constexpr double kYStar = kYoung / (2.0 * (1.0 - kPoisson * kPoisson));

inline double sphere_mass(double r) { return kDensity * (4.0 / 3.0) * kPi * r * r * r; }

// One line per check, collected into docs/physics-cohesion-rolling.md.
inline void report(const std::string& check, double expected, double measured, const std::string& tol) {
    std::printf("ENGINE | %s | %.6g | %.6g | %s\n", check.c_str(), expected, measured, tol.c_str());
}

inline double rel(double measured, double expected) {
    return std::fabs(measured - expected) / std::fabs(expected);
}

// Prints "TIME | name | seconds" when it goes out of scope; the name is the running test's,
// "Suite.Name".
class Timer {
public:
    Timer() : name_(current_test()), t0_(std::chrono::steady_clock::now()) {}
    ~Timer() {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
        std::printf("TIME | %s | %.2f s\n", name_.c_str(), s);
    }

private:
    static std::string current_test() {
        const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
        return info ? std::string(info->test_suite_name()) + "." + info->name() : "?";
    }
    std::string name_;
    std::chrono::steady_clock::time_point t0_;
};

inline std::string vec(const Vec3& v) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    return s.str();
}

struct Sphere {
    Vec3 x, v, w;
    double r = kRadius;
};

// The ball and plate materials, both pairs (ball-ball, ball-plate) with the same parameters, an
// optional plane z = 0 (normal +z, plate), and the spheres (ball). A key left empty (a model
// name "", an optional without value) is not written: the case takes its default.
struct Case {
    Vec3 gravity{0.0, 0.0, -kG};
    std::string rolling;
    std::string cohesion;
    std::string tangential;
    std::optional<bool> tangential_reduce;
    double friction = 0.8;
    double restitution = 0.5;
    std::optional<double> rolling_friction;
    std::optional<double> rolling_damping;
    std::optional<double> cohesion_energy_density;
    std::optional<double> surface_energy;
    std::map<std::string, std::map<std::string, double>> pair_keys;  // more keys of "ball-plate", "ball-ball"
    double skin = 0.0;  // 0: the default (0.25 x the smallest radius)
    bool plane = true;
    std::vector<Sphere> spheres;

    std::string toml() const {
        std::ostringstream s;
        s.precision(17);
        s << "[run]\ndt = " << kDt << "\nsteps = 1\nthreads = 1\ngravity = " << vec(gravity) << "\n[contact]\n";
        if (!rolling.empty()) s << "rolling = \"" << rolling << "\"\n";
        if (!cohesion.empty()) s << "cohesion = \"" << cohesion << "\"\n";
        if (!tangential.empty()) s << "tangential = \"" << tangential << "\"\n";
        if (tangential_reduce) s << "tangential_reduce = " << (*tangential_reduce ? "true" : "false") << "\n";
        for (const char* m : {"ball", "plate"})
            s << "[materials." << m << "]\nyoungs_modulus = " << kYoung << "\npoisson_ratio = " << kPoisson
              << "\ndensity = " << kDensity << "\n";
        for (const char* p : {"ball-plate", "ball-ball"}) {
            s << "[pairs." << p << "]\nrestitution = " << restitution << "\nfriction = " << friction << "\n";
            if (rolling_friction) s << "rolling_friction = " << *rolling_friction << "\n";
            if (rolling_damping) s << "rolling_damping = " << *rolling_damping << "\n";
            if (cohesion_energy_density) s << "cohesion_energy_density = " << *cohesion_energy_density << "\n";
            if (surface_energy) s << "surface_energy = " << *surface_energy << "\n";
            if (const auto it = pair_keys.find(p); it != pair_keys.end())
                for (const auto& [key, value] : it->second) s << key << " = " << value << "\n";
        }
        if (skin > 0.0) s << "[neighbor]\nskin = " << skin << "\n";
        if (plane)
            s << "[[walls]]\nkind = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n"
                 "material = \"plate\"\n";
        for (const Sphere& sp : spheres)
            s << "[[particles.spheres]]\nposition = " << vec(sp.x) << "\nvelocity = " << vec(sp.v)
              << "\nangular_velocity = " << vec(sp.w) << "\nradius = " << sp.r << "\nmaterial = \"ball\"\n";
        return s.str();
    }
};

// The engine from a case text, stepped on one thread: with one or two particles the OpenMP
// fork/join of every stage costs more than the work (run.threads is applied by the CLI only).
inline Simulation make_sim(const std::string& text) {
#ifdef _OPENMP
    omp_set_num_threads(1);
#endif
    return make_simulation_from_toml(text);
}

inline void step_once(Simulation& sim) { step(sim.model(), sim.state); }

}  // namespace rheo::test::ball_plate
