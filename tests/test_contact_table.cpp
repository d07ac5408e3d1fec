// The contact model table (src/contact/models.h): every reader of per-pair keys follows it, a
// key no selected model reads is a warning, and a model added in the test tree only
// (tests/support/toy_rolling.h) becomes selectable by a case with its key read, range-checked,
// echoed and passed to its kernel, and compile() accepts its registered combination (the runs:
// tests/test_contact_toy_run.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "contact/models.h"
#include "contact/registry.h"
#include "core/error.h"
#include "model/model.h"
#include "study/study_file.h"
#include "support/files.h"
#include "support/input_error.h"
#include "support/toy_rolling.h"

namespace {

using namespace rheo;
using rheo::test::expect_input_error;

// ---- the toy (tests/support/toy_rolling.h): a viscous rolling torque M_r = c (w_i - w_j) with
// one per-pair key; that header, its registration and the tests below and in
// test_contact_toy_run.cpp are all it takes; nothing under src/ names it.
using namespace rheo::test::toy;

// ---- cases

const char* kBase = R"([run]
steps = 10
dt = 1e-5
[contact]
tangential = "none"
)";

LoadedConfig load(const std::string& extra, const std::vector<std::string>& overrides = {}) {
    return load_config_string(std::string(kBase) + extra, "case.toml", overrides);
}

bool mentions(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(ContactTable, NamesAndKernelsFollowTheEnums) {
    EXPECT_EQ(kRollingNames[static_cast<int>(RollingModel::epsd3)], "epsd3");
    EXPECT_EQ(kCohesionNames[static_cast<int>(CohesionModel::jkr)], "jkr");
    EXPECT_EQ(kTangentialNames[static_cast<int>(TangentialModel::history)], "history");
    static_assert(std::is_same_v<RollingKernel<RollingModel::epsd3>::type, RollingEpsd3>);
    static_assert(std::is_same_v<CohesionKernel<CohesionModel::sjkr2>::type, CohesionSjkr2>);
    // The runtime view holds the same names, in the same order, then the registered toy.
    const auto names = contact_table().names(Family::rolling);
    ASSERT_EQ(names.size(), kRollingNames.size() + 1);
    for (std::size_t i = 0; i < kRollingNames.size(); ++i) EXPECT_EQ(names[i], kRollingNames[i]);
    EXPECT_EQ(names.back(), "toy");
}

TEST(ContactTable, RegistrationRefusesATakenNameSlotOrValue) {
    EXPECT_THROW(register_pair_key(kToyKey), std::logic_error);
    PairKey other = kToyKey;
    other.name = "toy_other";  // the same extra slot
    EXPECT_THROW(register_pair_key(other), std::logic_error);
    EXPECT_THROW(register_sub_model(Family::rolling, 5, "toy2", {}), std::logic_error);
    EXPECT_THROW(register_sub_model(Family::rolling, 6, "epsd", {}), std::logic_error);
    EXPECT_THROW(register_sub_model(Family::rolling, 6, "toy3", {"no_such_key"}), std::logic_error);
    // A law: not twice, not a built-in combination, not one naming a model the table lacks.
    EXPECT_THROW((register_contact_law<ToyLaw>({NormalModel::hertz, TangentialModel::none, CohesionModel::none, kToy})),
                 std::logic_error);
    EXPECT_THROW((register_contact_law<LawOf<TangentialModel::none, CohesionModel::none, RollingModel::cdt>>(
                     {NormalModel::hertz, TangentialModel::none, CohesionModel::none, RollingModel::cdt})),
                 std::logic_error);
    EXPECT_THROW((register_contact_law<ToyLaw>({NormalModel::hertz, TangentialModel::none, CohesionModel::none,
                                                static_cast<RollingModel>(7)})),
                 std::logic_error);
}

TEST(ContactTable, PairDefaultsAreTheTables) {
    const PairConfig pc("a", "b");
    for (const PairKey& k : contact_table().keys) EXPECT_EQ(k.of(pc), k.def) << k.name;
    // A pair the case adds gets them too, and must give the required ones.
    const LoadedConfig lc = load("[materials.m]\nyoungs_modulus = 1e7\npoisson_ratio = 0.3\ndensity = 1000\n"
                                 "[pairs.m-m]\nrestitution = 0.5\nfriction = 0.2\n");
    const PairConfig& added = lc.config.pairs.back();
    ASSERT_EQ(added.a, "m");
    EXPECT_EQ(added.rolling_damping, 0.3);
    EXPECT_EQ(added.rolling_stiffness, 2.25);
    expect_input_error([] { load("[materials.m]\nyoungs_modulus = 1e7\npoisson_ratio = 0.3\ndensity = 1000\n"
                                 "[pairs.m-m]\nfriction = 0.2\n"); },
                       {"case.toml", "pairs.m-m.restitution", "is required"});
}

TEST(ContactTable, WithoutCohesionZeroesTheFillOffKeysOnly) {
    PairParams p;
    double v = 1.0;
    for (const PairKey& k : contact_table().keys) k.of(p) = (v += 1.0);
    PairParams q = p;
    without_cohesion(q);
    int zeroed = 0;
    for (const PairKey& k : contact_table().keys) {
        EXPECT_EQ(k.of(q), k.fill_off ? 0.0 : k.of(p)) << k.name;
        zeroed += k.fill_off;
    }
    EXPECT_EQ(q.cohesion_energy_density, 0.0);
    EXPECT_EQ(q.surface_energy, 0.0);
    EXPECT_EQ(zeroed, 2);
    EXPECT_EQ(q.y_eff, p.y_eff);
}

// The study's "does this key change the bed" and the fill's without_cohesion() read one table:
// the keys the fill zeroes (both cohesion keys) share a bed when the fill settles without them.
TEST(ContactTable, BedRelevanceFollowsTheTable) {
    for (const PairKey& k : contact_table().keys) {
        const std::string key = "pairs.particle-particle." + std::string(k.name);
        EXPECT_TRUE(study::bed_relevant_key(key, true)) << key;
        EXPECT_EQ(study::bed_relevant_key(key, false), k.bed == BedEffect::always) << key;
        if (k.bed == BedEffect::unless_fill_off) {
            EXPECT_TRUE(k.fill_off) << key;
        }
    }
    EXPECT_FALSE(study::bed_relevant_key("pairs.particle-particle.cohesion_energy_density", false));
    EXPECT_FALSE(study::bed_relevant_key("pairs.particle-particle.surface_energy", false));
    EXPECT_TRUE(study::bed_relevant_key("pairs.particle-particle.rolling_friction", false));
}

TEST(ContactTable, CoarseGrainingScalesTheKeysTheTableMarks) {
    const LoadedConfig plain = load("");
    const LoadedConfig cg = load("[particles.coarse_grain]\nscale = 2\n");
    ASSERT_EQ(plain.config.pairs.size(), cg.config.pairs.size());
    for (std::size_t i = 0; i < cg.config.pairs.size(); ++i)
        for (const PairKey& k : contact_table().keys)
            EXPECT_EQ(k.of(cg.config.pairs[i]),
                      k.of(plain.config.pairs[i]) * (k.coarse_grain == CoarseGrainRule::cohesion ? 2.0 : 1.0))
                << k.name;
    EXPECT_EQ(cg.config.pairs[0].cohesion_energy_density, 2e5);
}

// ---- a key no selected model reads

TEST(ContactTable, UnusedKeyIsAWarningNamingTheKeyAndTheModels) {
    const LoadedConfig lc = load("cohesion = \"sjkr\"\n[pairs.particle-particle]\nsurface_energy = 0.05\n");
    ASSERT_EQ(lc.config.warnings.size(), 1u);
    const std::string& w = lc.config.warnings[0];
    for (const char* part : {"case.toml:8", "pairs.particle-particle.surface_energy", "= 0.05", "has no effect",
                             "cohesion = \"jkr\"", "cohesion = \"sjkr\""})
        EXPECT_TRUE(mentions(w, part)) << part << " not in: " << w;
    EXPECT_EQ(lc.resolved["pairs"]["particle-particle"]["surface_energy"], 0.05);  // still echoed
    // compile() passes it on with its own (printed by validate and run, summary.json "warnings").
    EXPECT_EQ(compile(lc.config).warnings.at(0), w);

    // Read by the selected model: no warning; defaults never warn; --set does.
    EXPECT_TRUE(load("cohesion = \"jkr\"\n[pairs.particle-particle]\nsurface_energy = 0.05\n").config.warnings.empty());
    EXPECT_TRUE(load("cohesion = \"sjkr2\"\n[pairs.particle-particle]\ncohesion_energy_density = 10\n")
                    .config.warnings.empty());
    EXPECT_TRUE(load("").config.warnings.empty());
    const LoadedConfig set = load("", {"pairs.particle-blade.rolling_damping=0.1"});
    ASSERT_EQ(set.config.warnings.size(), 1u);
    EXPECT_TRUE(mentions(set.config.warnings[0], "--set")) << set.config.warnings[0];
    EXPECT_TRUE(mentions(set.config.warnings[0], "rolling = \"epsd\", rolling = \"epsd3\"")) << set.config.warnings[0];
    // friction is read by tangential = "history"; this case has "none".
    EXPECT_EQ(load("[pairs.particle-particle]\nfriction = 0.3\n").config.warnings.size(), 1u);
}

#ifdef RHEODEM_EXE
TEST(ContactTable, UnusedKeyWarningReachesValidateAndSummary) {
    const auto d = rheo::test::temp_dir("contact_table_warning");
    const std::string text = std::string(kBase) +
                             "[[particles.spheres]]\nposition = [0, 0, 0.5]\nradius = 0.001\n"
                             "[pairs.particle-particle]\nsurface_energy = 0.05\n";
    std::ofstream(d / "case.toml") << text;
    std::string log;
    ASSERT_EQ(rheo::test::shell(std::string(RHEODEM_EXE) + " validate " + (d / "case.toml").string(),
                                d / "validate.log", &log), 0) << log;
    EXPECT_TRUE(mentions(log, "warning: ")) << log;
    EXPECT_TRUE(mentions(log, "pairs.particle-particle.surface_energy")) << log;
    ASSERT_EQ(rheo::test::run_case_cli(d, "run", text, "-q", &log), 0) << log;
    const auto summary = nlohmann::json::parse(rheo::test::slurp(d / "run" / "summary.json"));
    ASSERT_EQ(summary["warnings"].size(), 1u) << summary["warnings"].dump();
    EXPECT_TRUE(mentions(summary["warnings"][0].get<std::string>(), "pairs.particle-particle.surface_energy"));
}

// What BedRelevanceFollowsTheTable relies on for surface_energy: with the fill's cohesion off,
// a JKR bed settles to the same bits whatever the surface energy (its range still widens the
// neighbour search), and with it on the bed differs (the comparison can fail).
TEST(ContactTable, JkrSurfaceEnergyDoesNotChangeABedFilledWithoutCohesion) {
    const auto d = rheo::test::temp_dir("contact_table_jkr_bed");
    const std::string text = R"([run]
rayleigh_fraction = 0.25
threads = 2
[contact]
cohesion = "jkr"
[vessel]
preset = "ft4-25mm"
[particles.fill]
count = 40
diameter = 0.0025
settle_min_time = 0.01
settle_max_time = 0.05
[program]
preset = "custom"
[[program.step]]
kind = "fill"
[[program.step]]
kind = "settle"
)";
    std::string log;
    auto bed = [&](const std::string& name, const std::string& gamma, bool fill_cohesion) {
        const std::string set = " --set pairs.particle-particle.surface_energy=" + gamma +
                                " --set pairs.particle-vessel.surface_energy=" + gamma +
                                (fill_cohesion ? " --set particles.fill.cohesion=true" : "");
        EXPECT_EQ(rheo::test::run_case_cli(d, name, text, "-q" + set, &log), 0) << log;
        return rheo::test::slurp(d / name / "bed_settled.csv");
    };
    const std::string none = bed("g0", "0", false);
    ASSERT_FALSE(none.empty());
    EXPECT_EQ(bed("g1", "1", false), none);
    EXPECT_NE(bed("g1c", "1", true), none);
}
#endif

// ---- the toy model, end to end through the table

TEST(ContactTableToy, ACaseSelectsItAndItsKeyIsReadEchoedAndChecked) {
    const LoadedConfig lc = load("rolling = \"toy\"\n[pairs.particle-particle]\ntoy_rolling_viscosity = 2.5e-7\n");
    EXPECT_EQ(lc.config.contact.models.rolling, kToy);
    EXPECT_TRUE(lc.config.warnings.empty()) << lc.config.warnings.at(0);
    EXPECT_EQ(lc.resolved["contact"]["rolling"], "toy");
    EXPECT_EQ(lc.resolved["pairs"]["particle-particle"]["toy_rolling_viscosity"], 2.5e-7);
    EXPECT_EQ(lc.resolved["pairs"]["particle-blade"]["toy_rolling_viscosity"], 0.0);  // the default, echoed
    EXPECT_EQ(lc.config.pairs[0].extra[ToyRolling::kSlot], 2.5e-7);

    expect_input_error([] { load("rolling = \"toy\"\n[pairs.particle-particle]\ntoy_rolling_viscosity = -1\n"); },
                       {"case.toml", "pairs.particle-particle.toy_rolling_viscosity", "-1", ">= 0",
                        "toy rolling viscosity"});
    // Its key under another rolling model is a warning like any other.
    const LoadedConfig other = load("[pairs.particle-particle]\ntoy_rolling_viscosity = 1e-7\n");
    ASSERT_EQ(other.config.warnings.size(), 1u);
    EXPECT_TRUE(mentions(other.config.warnings[0], "rolling = \"toy\"")) << other.config.warnings[0];
    // An unknown name lists it among the allowed ones.
    expect_input_error([] { load("rolling = \"toys\"\n"); }, {"contact.rolling", "toys", "epsd3", "toy"});
}

TEST(ContactTableToy, ItsValueReachesItsKernel) {
    const LoadedConfig lc = load("rolling = \"toy\"\n[pairs.particle-particle]\ntoy_rolling_viscosity = 2.5e-7\n");
    const Config& c = lc.config;
    const PairParams p = make_pair_params(c.materials[0], c.materials[0], c.pairs[0], c.contact);
    EXPECT_EQ(p.extra[ToyRolling::kSlot], 2.5e-7);
    ContactGeometry g;
    g.n = {0, 0, 1};
    g.overlap = 1e-6;
    g.r_i = g.r_j = 1e-3;
    g.r_eff = 0.5e-3;
    g.m_i = g.m_j = 1e-5;
    g.m_eff = 0.5e-5;
    g.w_i = {3.0, 0.0, 0.0};
    g.w_j = {-1.0, 2.0, 0.0};
    ContactResult out;
    int calls = 0;
    const bool found = dispatch_law_in<kTangentialModels, kCohesionModels, kRollingWithToy>(
        c.contact.models, [&](auto law) {
            using Law = typename decltype(law)::type;
            if constexpr (std::is_same_v<Law, ContactLaw<TangentialNone, CohesionNone, ToyRolling>>) {
                ++calls;
                EXPECT_TRUE(Law::evaluate(p, g, 1e-6, nullptr, out));
            } else {
                ADD_FAILURE() << "another law was chosen";
            }
        });
    ASSERT_TRUE(found);
    EXPECT_EQ(calls, 1);
    // No tangential force: T_i = -M_r, T_j = +M_r with M_r = c (w_i - w_j).
    EXPECT_DOUBLE_EQ(out.torque_i.x, -2.5e-7 * 4.0);
    EXPECT_DOUBLE_EQ(out.torque_i.y, 2.5e-7 * 2.0);
    EXPECT_DOUBLE_EQ(out.torque_j.x, 2.5e-7 * 4.0);

    // The registered combination has kernels: compile() accepts it with the law's facts (the
    // toy's runs: test_contact_toy_run.cpp). Another combination with the toy has none: refused
    // with a clear message rather than run without its kernel.
    EXPECT_FALSE(has_builtin_kernels(c.contact.models));
    ASSERT_TRUE(has_kernels(c.contact.models));
    const CompiledCase cc = compile(c);
    EXPECT_EQ(cc.model.models.rolling, kToy);
    EXPECT_EQ(cc.model.history_stride, 0);
    EXPECT_TRUE(cc.model.history_mirror.empty());
    EXPECT_EQ(cc.model.interaction_range, 0.0);
    const LoadedConfig sjkr = load("cohesion = \"sjkr\"\nrolling = \"toy\"\n");
    EXPECT_FALSE(has_kernels(sjkr.config.contact.models));
    expect_input_error([&] { compile(sjkr.config); },
                       {"case.toml", "cohesion = \"sjkr\"", "rolling = \"toy\"", "no kernel is registered"});
}

}  // namespace
