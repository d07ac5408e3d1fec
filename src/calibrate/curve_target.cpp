// curve_target.cpp: see curve_target.h.
#include "calibrate/curve_target.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "core/input_file.h"

namespace rheo::calibrate {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_csv(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

bool parse_double(const std::string& text, double& v) {
    std::size_t used = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    while (used < text.size() && (text[used] == ' ' || text[used] == '\r')) ++used;
    return used == text.size() && std::isfinite(v);
}

std::string strip_cr(std::string s) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
}

}  // namespace

std::string curve_bin_response(int test, double height_mm) { return fmt::format("gradient_t{}_h{:.2f}", test, height_mm); }

void check_curve_points(const std::vector<CurvePoint>& points, const std::string& where) {
    if (points.empty()) throw InputError(where + ": no points: a curve needs at least one height");
    for (std::size_t i = 0; i < points.size(); ++i) {
        const CurvePoint& p = points[i];
        if (!std::isfinite(p.height_mm) || !std::isfinite(p.value) || !std::isfinite(p.sd))
            throw InputError(fmt::format("{}: point {}: every number must be finite", where, i + 1));
        if (!(p.sd > 0))
            throw InputError(fmt::format("{}: point {} (height {} mm): sd = {}: need sd > 0", where, i + 1,
                                         p.height_mm, p.sd));
        if (i > 0 && !(p.height_mm > points[i - 1].height_mm))
            throw InputError(fmt::format("{}: point {}: height {} mm after {} mm: heights must increase strictly",
                                         where, i + 1, p.height_mm, points[i - 1].height_mm));
    }
}

std::vector<CurvePoint> read_curve_file(const std::string& path) {
    const std::string text = read_input_file(path, "curve file");
    std::istringstream in(text);
    std::string line;
    int n = 0;
    std::vector<CurvePoint> points;
    bool header = false;
    while (std::getline(in, line)) {
        ++n;
        line = strip_cr(line);
        if (line.empty()) continue;
        const auto cells = split_csv(line);
        if (!header) {
            if (cells != std::vector<std::string>{"height_mm", "gradient_mJ_per_mm", "sd"})
                throw InputError(fmt::format("{}:{}: header '{}': expected 'height_mm,gradient_mJ_per_mm,sd'", path,
                                             n, line));
            header = true;
            continue;
        }
        CurvePoint p;
        if (cells.size() != 3 || !parse_double(cells[0], p.height_mm) || !parse_double(cells[1], p.value) ||
            !parse_double(cells[2], p.sd))
            throw InputError(fmt::format("{}:{}: '{}': expected three finite numbers height_mm,gradient_mJ_per_mm,sd",
                                         path, n, line));
        points.push_back(p);
        try {
            check_curve_points(points, path);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}:{}: {}", path, n, std::string(e.what()).substr(path.size() + 2)));
        }
    }
    if (!header) throw InputError(path + ": empty: expected the header 'height_mm,gradient_mJ_per_mm,sd' and rows");
    check_curve_points(points, path);
    return points;
}

double default_bin_width(const std::vector<CurvePoint>& points) {
    double w = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < points.size(); ++i) w = std::min(w, points[i].height_mm - points[i - 1].height_mm);
    return std::isfinite(w) ? w : 1.0;
}

double bin_mean(const std::vector<double>& heights, const std::vector<double>& gradients, const CurveBin& bin) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < heights.size() && i < gradients.size(); ++i)
        if (std::abs(heights[i] - bin.height_mm) <= bin.half_width_mm) {
            sum += gradients[i];
            ++n;
        }
    return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

bool read_test_curve(const std::string& run_dir, int test, std::vector<double>& heights,
                     std::vector<double>& gradients) {
    heights.clear();
    gradients.clear();
    for (int k = 1; k < 1000; ++k) {
        const fs::path f = fs::path(run_dir) / fmt::format("traverse_{:02d}.csv", k);
        if (!fs::exists(f)) break;
        const auto text = read_whole_file(f.string());
        if (!text) return false;
        std::istringstream in(*text);
        std::string line;
        if (!std::getline(in, line)) continue;
        const auto head = split_csv(strip_cr(line));
        const auto col = [&](const char* name) {
            return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
        };
        const std::size_t ch = col("height_mm"), cg = col("energy_gradient_mJ_per_mm"), ck = col("kind"),
                          ct = col("test");
        if (ch >= head.size() || cg >= head.size() || ck >= head.size() || ct >= head.size()) return false;
        const std::string number = std::to_string(test);
        while (std::getline(in, line)) {
            const auto cells = split_csv(strip_cr(line));
            if (cells.size() != head.size() || cells[ck] != "test" || cells[ct] != number) continue;
            double h = 0, g = 0;
            if (!parse_double(cells[ch], h) || !parse_double(cells[cg], g)) return false;
            heights.push_back(h);
            gradients.push_back(g);
        }
    }
    return !heights.empty();
}

}  // namespace rheo::calibrate
