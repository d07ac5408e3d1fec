// progress.cpp: see progress.h.
#include "run/progress.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace rheo {

std::string format_duration(double s) {
    if (!(s >= 0)) return "?";
    const long long t = std::llround(s);
    if (t < 60) return fmt::format("{} s", t);
    if (t < 3600) return fmt::format("{} min {:02d} s", t / 60, t % 60);
    const long long m = (t + 30) / 60;  // to the minute
    return fmt::format("{} h {:02d} min", m / 60, m % 60);
}

namespace {

std::string eta(double s, bool bound) {
    if (s < 0) return "ETA ?";
    return fmt::format("ETA {}{}", bound ? "<= " : "", format_duration(s));
}

}  // namespace

std::string progress_line(const ProgressReport& r, bool bar) {
    const double f = std::clamp(r.phase_fraction, 0.0, 1.0);
    std::string line = "  " + r.phase;
    if (bar) {
        const int w = 30, fill = static_cast<int>(f * w);
        line += fmt::format(" [{}{}]", std::string(fill, '#'), std::string(w - fill, '.'));
    }
    line += fmt::format(" {:5.1f}%  t = {:.4f} s  ", 100 * f, r.time_s);
    if (!r.note.empty()) line += r.note + "  ";
    line += fmt::format("elapsed {}  {}", format_duration(r.elapsed_s), eta(r.phase_eta_s, r.phase_eta_bound));
    if (r.whole)
        line += fmt::format("  | program {}  {}",
                            r.run_fraction >= 0 ? fmt::format("{:.0f}%", 100 * std::clamp(r.run_fraction, 0.0, 1.0))
                                                : std::string("?%"),
                            eta(r.run_eta_s, r.run_eta_bound));
    return line;
}

}  // namespace rheo
