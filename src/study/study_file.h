// study_file.h: a parametric study file (TOML, docs/studies.md) -> the list of cases.
//
// The study file names a base case, the factors (any numeric case key by dotted name, or a
// string or boolean key as a categorical factor: stats/design.h Factor::Type) and a design; every design point is run `replicates` times with fill seeds from derive_seed().
// load_study() reads and validates everything before anything runs: unknown keys, factor keys
// that are not keys of the base case, and factor values the case would reject are all
// InputError (exit 2) naming the file, key and value.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "stats/design.h"

namespace rheo::study {

// A study's factors and design matrix are the design vocabulary of stats/design.h.
using stats::Factor;
using stats::Matrix;

struct Case {
    int index = 0;        // position in the study, 0-based (point-major, replicate-minor)
    int point = 0;        // design point
    int replicate = 0;    // 0-based replicate
    std::string id;       // directory name "p0003_r01"
    std::uint64_t seed = 0;
    std::vector<double> values;          // factor values (level indices of categorical ones), in [[factors]] order
    std::vector<std::string> overrides;  // every --set of the case (study, factors, run.seed)
    std::string bed_key;                 // cases with the same bed_key fill the same bed
};

struct Study {
    std::string file;         // the study file
    std::string name;
    std::string base_case;    // absolute path
    std::uint64_t master_seed = 1;
    int replicates = 1;
    std::string seeds = "common";   // "common" or "per-point"
    bool reuse_beds = true;
    std::vector<std::string> overrides;  // [study] set: applied to every case first
    std::string design;                  // design kind
    std::vector<Factor> factors;
    Matrix points;                        // [point][factor] values
    std::vector<std::string> defining_relation;  // fractional factorial only
    int resolution = 0;
    std::vector<Case> cases;
    // Beds prepared outside this study (bed_key, path of its bed_settled.csv): a case whose
    // bed_key is among them starts from that bed instead of filling (after the study's own
    // finished beds). Set by `rheodem calibrate` to reuse an earlier round's beds; not part of
    // the plan (the results are the same bits either way).
    std::vector<std::pair<std::string, std::string>> earlier_beds;
};

Study load_study(const std::string& path);

// True when a --set key can change the prepared bed (fill and settle); false only for the
// blade, the program's test settings (not program.preset), outputs and run.threads, and for a
// pairs.*.KEY whose contact model table entry has bed = unless_fill_off (the cohesion energy
// density: contact/models.h) when the fill settles without cohesion (`fill_cohesion` false,
// the default of particles.fill.cohesion: the fill's without_cohesion() zeroes it until
// settling has ended).
bool bed_relevant_key(const std::string& key, bool fill_cohesion = true);

// A case's bed group from its --set entries: the bed-relevant ones (bed_relevant_key), in order.
std::string bed_key_of(const std::vector<std::string>& overrides, bool fill_cohesion = true);

}  // namespace rheo::study
