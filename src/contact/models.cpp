// models.cpp: the runtime view of the contact model table (see models.h).
#include "contact/models.h"

#include <stdexcept>
#include <string>

namespace rheo {

namespace {

template <auto& Table>
void add_family(ContactTable& t, Family f) {
    std::apply([&](const auto&... m) {
        auto add = [&](int id, std::string_view name, const auto& keys) {
            SubModelInfo info{f, id, name, {}};
            for (std::string_view k : keys)
                if (!k.empty()) info.keys.push_back(k);
            t.models.push_back(std::move(info));
        };
        (add(static_cast<int>(std::remove_cvref_t<decltype(m)>::id), m.name, m.keys), ...);
    }, Table);
}

ContactTable& table() {
    static ContactTable t = [] {
        ContactTable b;
        b.keys.assign(std::begin(kPairKeys), std::end(kPairKeys));
        add_family<kNormalModels>(b, Family::normal);
        add_family<kTangentialModels>(b, Family::tangential);
        add_family<kCohesionModels>(b, Family::cohesion);
        add_family<kRollingModels>(b, Family::rolling);
        return b;
    }();
    return t;
}

}  // namespace

const PairKey* ContactTable::key(std::string_view name) const {
    for (const PairKey& k : keys)
        if (k.name == name) return &k;
    return nullptr;
}

const SubModelInfo* ContactTable::model(Family f, std::string_view name) const {
    for (const SubModelInfo& m : models)
        if (m.family == f && m.name == name) return &m;
    return nullptr;
}

const SubModelInfo* ContactTable::model(Family f, int id) const {
    for (const SubModelInfo& m : models)
        if (m.family == f && m.id == id) return &m;
    return nullptr;
}

std::vector<std::string_view> ContactTable::names(Family f) const {
    std::vector<std::string_view> out;
    for (const SubModelInfo& m : models)
        if (m.family == f) out.push_back(m.name);
    return out;
}

std::string_view ContactTable::name_of(const ContactModels& m, Family f) const {
    const SubModelInfo* info = model(f, model_id(m, f));
    return info ? info->name : std::string_view("?");
}

bool ContactTable::used(const ContactModels& m, std::string_view key) const {
    for (Family f : {Family::normal, Family::tangential, Family::cohesion, Family::rolling})
        if (const SubModelInfo* info = model(f, model_id(m, f)))
            for (std::string_view k : info->keys)
                if (k == key) return true;
    return false;
}

std::string ContactTable::users(std::string_view key) const {
    std::string out;
    for (const SubModelInfo& m : models)
        for (std::string_view k : m.keys)
            if (k == key) {
                if (!out.empty()) out += ", ";
                out += std::string(family_name(m.family)) + " = \"" + std::string(m.name) + "\"";
            }
    return out.empty() ? "no model" : out;
}

std::string ContactTable::selected(const ContactModels& m, std::string_view key) const {
    std::string out;
    for (Family f : {Family::normal, Family::tangential, Family::cohesion, Family::rolling}) {
        bool reads = false;
        for (const SubModelInfo& info : models)
            for (std::string_view k : info.keys) reads = reads || (info.family == f && k == key);
        if (reads)
            out += (out.empty() ? "" : ", ") + std::string(family_name(f)) + " = \"" +
                   std::string(name_of(m, f)) + "\"";
    }
    return out;
}

PairKeys ContactTable::defaults() const {
    PairKeys k;
    for (const PairKey& p : keys) p.of(k) = p.def;
    return k;
}

const ContactTable& contact_table() { return table(); }

void register_pair_key(const PairKey& key) {
    ContactTable& t = table();
    if (key.name.empty() || t.key(key.name))
        throw std::logic_error("register_pair_key: the name '" + std::string(key.name) + "' is empty or taken");
    if ((key.field == nullptr) == (key.slot < 0) || key.slot >= kExtraPairKeys)
        throw std::logic_error("register_pair_key: '" + std::string(key.name) +
                               "' needs a PairKeys field or a free PairKeys::extra slot");
    for (const PairKey& k : t.keys)
        if ((key.field && k.field == key.field) || (key.slot >= 0 && k.slot == key.slot))
            throw std::logic_error("register_pair_key: '" + std::string(key.name) + "' uses the place of '" +
                                   std::string(k.name) + "'");
    t.keys.push_back(key);
}

void register_sub_model(Family f, int id, std::string_view name, std::vector<std::string_view> keys) {
    ContactTable& t = table();
    if (name.empty() || t.model(f, name) || t.model(f, id))
        throw std::logic_error("register_sub_model: " + std::string(family_name(f)) + " '" + std::string(name) +
                               "' (value " + std::to_string(id) + "): name or value taken");
    for (std::string_view k : keys)
        if (!t.key(k))
            throw std::logic_error("register_sub_model: '" + std::string(name) + "' reads the undeclared key '" +
                                   std::string(k) + "'");
    t.models.push_back({f, id, name, std::move(keys)});
}

void without_cohesion(PairParams& p) {
    for (const PairKey& k : contact_table().keys)
        if (k.fill_off) k.of(p) = 0.0;
}

}  // namespace rheo
