// curve_target.h: the energy gradient curve against height as a calibration target
// (docs/calibration.md "Curve targets"). A [[targets]] table with `curve = "energy_gradient"`
// gives, for one FT4 test (a downward traverse of kind "test", its test number), measured
// gradients at heights with their SDs (inline `points` or a CSV file); each height is a bin of
// width `bin_mm` centred on it and becomes one scalar target (its own surrogate) whose simulated
// value is the mean energy_gradient_mJ_per_mm of the traverse's rows inside the bin.
#pragma once

#include <string>
#include <vector>

namespace rheo::calibrate {

struct CurvePoint {
    double height_mm = 0;
    double value = 0;   // measured energy gradient, mJ/mm
    double sd = 0;      // its standard deviation (> 0), mJ/mm
};

struct CurveBin {
    int test = 0;              // FT4 test number (>= 1)
    double height_mm = 0;      // bin centre
    double half_width_mm = 0;  // rows with |height - centre| <= half width are averaged
};

// The scalar response name of a bin: "gradient_t7_h12.50" (test 7, 12.50 mm).
std::string curve_bin_response(int test, double height_mm);

// A curve file: a header line `height_mm,gradient_mJ_per_mm,sd`, then one row per height
// (heights strictly increasing, sd > 0, every number finite). InputError naming the file and line.
std::vector<CurvePoint> read_curve_file(const std::string& path);

// Checks measured points (at least one, heights strictly increasing, finite values, sd > 0);
// InputError naming `where`.
void check_curve_points(const std::vector<CurvePoint>& points, const std::string& where);

// The default bin width: the smallest spacing of consecutive heights (1 mm for a single height).
double default_bin_width(const std::vector<CurvePoint>& points);

// Mean of `gradients` over the rows whose height lies in the bin; NaN when none does.
double bin_mean(const std::vector<double>& heights, const std::vector<double>& gradients, const CurveBin& bin);

// The rows of test `test` (kind "test", that test number) of a run directory's traverse_NN.csv
// files: heights (mm) and energy gradients (mJ/mm). False when the directory has no such rows or
// a file cannot be read.
bool read_test_curve(const std::string& run_dir, int test, std::vector<double>& heights,
                     std::vector<double>& gradients);

}  // namespace rheo::calibrate
