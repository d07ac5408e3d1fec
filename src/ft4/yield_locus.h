// yield_locus.h: the shear cell's yield locus and its Mohr circles (docs/ft4-modules.md section 2;
// the Jenike / Schulze construction of ASTM D6773 / D7891, computed here, tag [C]).
//   linear fit through the failure points (not the pre-shear point):  tau = c + sigma tan(phi)
//   unconfined yield strength (circle through the origin tangent to the locus):
//       sigma_c = 2 c (1 + sin phi) / cos phi
//   major principal stress (circle through the pre-shear point tangent to the locus): centre
//   sigma_m, radius r = sigma_m sin phi + c cos phi, sigma_1 = sigma_m + r. Of the two such
//   circles, the one that touches the locus at sigma_t = sigma_m - r sin phi <= sigma_pre (the
//   smaller root): the measured locus ends at the pre-shear point; the other circle touches its
//   extrapolation beyond it (docs/ft4-modules.md explains the choice).
//   ffc = sigma_1 / sigma_c, effective angle of internal friction phi_e = asin(r / sigma_m)
// Edge cases (each leaves a sentence in `notes`; the JSON writes NaN and inf as null):
//   - fewer than 2 failure points, or all at one normal stress: no fit; every locus value NaN.
//   - c < 0: kept as fitted, `negative_cohesion` set and noted; the locus meets tau = 0 at a
//     positive sigma, no circle through the origin touches it: sigma_c = 0, ffc = +inf.
//   - c = 0 (or within 1e-12 of the largest failure shear stress, taken as rounding and set to
//     0): sigma_c = 0, ffc = +inf (noted).
//   - slope <= 0 (phi <= 0): no Mohr construction; sigma_c, sigma_1, ffc, phi_e NaN.
//   - the pre-shear point above the locus (the locus steeper than the pre-shear point allows):
//     no circle through it is tangent to the locus; sigma_1, ffc and phi_e NaN.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rheo {

struct ShearPoint { double normal_stress = 0; double shear_stress = 0; };  // [Pa]

struct YieldLocus {
    ShearPoint pre_shear;                  // mean steady pre-shear (sigma_pre, tau_pre)
    std::vector<ShearPoint> points;        // failure points (incipient failure, peak tau)
    double slope = 0, cohesion = 0;        // tau = cohesion + slope * sigma  [-], [Pa]
    double angle_internal_friction_deg = 0;// atan(slope)
    double unconfined_yield_strength = 0;  // [Pa] sigma_c
    double major_principal_stress = 0;     // [Pa] sigma_1
    double ffc = 0;                        // sigma_1 / sigma_c (+inf when sigma_c <= 0; null in JSON, see notes)
    double effective_angle_deg = 0;        // asin(r / sigma_m)
    double r_squared = 0;                  // of the linear fit
    // Beyond the brief's fields: the MPS circle (centre and radius [Pa], NaN without one), the
    // negative-cohesion flag and one sentence per edge case met, in the order they were met.
    double mps_circle_centre = 0, mps_circle_radius = 0;
    bool negative_cohesion = false;
    std::vector<std::string> notes;
};

// Throws std::invalid_argument for a non-finite stress (a program error, not an edge case).
YieldLocus yield_locus(ShearPoint pre_shear, const std::vector<ShearPoint>& failure);

// The torque-to-stress conversion both shear tests use: uniform tau over a disc of radius R,
// T = integral of tau r dA = 2 pi tau R^3 / 3, so tau = 3 T / (2 pi R^3) [Pa] from T [N m], R [m]
// (whether the FT4 uses it is not verified, tag [R]). Throws std::invalid_argument unless
// radius is finite and > 0.
double shear_stress_of_torque(double torque, double radius);

// The "shear_cell" object without the per-point pre-shear stresses (shear_cell_output.h): kPa
// keys; NaN and inf are null, "notes" the sentences.
void to_json(nlohmann::ordered_json& j, const YieldLocus& y);

}  // namespace rheo
