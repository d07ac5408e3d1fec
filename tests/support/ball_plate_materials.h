// ball_plate_materials.h: the [materials] and [pairs] of the mesh-body engine tests
// (test_mesh_engine.cpp, test_servo.cpp): "ball" spheres (E = 10 MPa, nu = 0.25, 2500 kg/m^3)
// and a stiffer steel-like "plate" (E = 100 MPa, nu = 0.3, 7800 kg/m^3), e = 0.6, mu = 0.4.
#pragma once

namespace rheo::test {

inline constexpr const char* kBallPlateMaterials = R"(
[materials.ball]
youngs_modulus = 1e7
poisson_ratio = 0.25
density = 2500
[materials.plate]
youngs_modulus = 1e8
poisson_ratio = 0.3
density = 7800
[pairs.ball-plate]
restitution = 0.6
friction = 0.4
[pairs.ball-ball]
restitution = 0.6
friction = 0.4
)";

}  // namespace rheo::test
