// checks.cpp: numerical failure detection (tier c of the error policy). Cheap per-particle tests
// after each step; the lowest offending index is reported so the message is deterministic.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "state/team_rows.h"
#include "step/step.h"

namespace rheo {

namespace {

double overlap_ratio(const State& s, int i) {
    return std::max(s.row_max_overlap[i], s.boundary_max_overlap[i]);
}

}  // namespace

void scan_state(const Model& m, const State& s, StateScan& scan) {
    const double vmax2 = m.checks.max_speed * m.checks.max_speed;
    int bad = s.n;
    double worst = 0.0;
    const Rows rows = team_rows(s);
    for (int i = rows.begin; i < rows.end; ++i) {
        const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
        const bool finite = std::isfinite(s.x[i] + s.y[i] + s.z[i]) && std::isfinite(v2) &&
                            std::isfinite(s.wx[i] + s.wy[i] + s.wz[i]);
        const bool outside = s.x[i] < m.domain_lo.x || s.x[i] > m.domain_hi.x || s.y[i] < m.domain_lo.y ||
                             s.y[i] > m.domain_hi.y || s.z[i] < m.domain_lo.z || s.z[i] > m.domain_hi.z;
        const double overlap = overlap_ratio(s, i);
        worst = std::max(worst, overlap);
        if (!finite || outside || v2 > vmax2 || overlap > m.checks.max_overlap)
            bad = i < bad ? i : bad;
    }
#pragma omp critical(rheo_scan_state)
    {
        scan.bad = std::min(scan.bad, bad);
        scan.worst = std::max(scan.worst, worst);
    }
}

void report_state(const Model& m, State& s, const StateScan& scan) {
    if (s.diag.failed) return;
    s.diag.max_overlap_ratio = scan.worst;
    if (scan.bad >= s.n) return;
    const int i = scan.bad;
    const double v = std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
    std::string what;
    if (!std::isfinite(s.x[i] + s.y[i] + s.z[i]) || !std::isfinite(v))
        what = "its position or velocity is NaN/Inf";
    else if (v > m.checks.max_speed)
        what = fmt::format("its speed {:.4g} m/s exceeds checks.max_speed = {} m/s", v,
                           m.checks.max_speed);
    else if (overlap_ratio(s, i) <= m.checks.max_overlap)
        what = fmt::format("it left the domain [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m "
                           "(the initial extent grown by checks.domain_margin = {} m)",
                           m.domain_lo.x, m.domain_hi.x, m.domain_lo.y, m.domain_hi.y, m.domain_lo.z,
                           m.domain_hi.z, m.checks.domain_margin);
    else
        what = fmt::format("an overlap of {:.3g} of the smaller radius exceeds checks.max_overlap "
                           "= {}", overlap_ratio(s, i), m.checks.max_overlap);
    s.diag.failed = true;
    s.diag.fail_particle = s.id[i];
    s.diag.fail_step = s.step;
    s.diag.failure = fmt::format(
        "numerical failure at step {} (t = {:.6g} s): particle {} at ({:.4g}, {:.4g}, {:.4g}) m: "
        "{}. Likely cause: the time step dt = {:.3g} s is {:.2f} of the Rayleigh time T_R = {:.3g} s"
        "{}; or the contacts are too stiff for dt, or a wall or body is driven into a jammed bed",
        s.step, s.time, s.id[i], s.x[i], s.y[i], s.z[i], what, m.dt, m.dt / m.rayleigh_time,
        m.rayleigh_time, m.dt > 0.3 * m.rayleigh_time ? " (above 0.3: too large)" : "");
}

}  // namespace rheo
