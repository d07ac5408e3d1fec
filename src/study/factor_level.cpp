// factor_level.cpp: see factor_level.h.
#include "study/factor_level.h"

#include <cmath>

#include <fmt/format.h>

namespace rheo::study {

namespace {

// A TOML basic string: quotes, backslashes and control characters escaped.
std::string toml_string(const std::string& s) {
    std::string out = "\"";
    for (const char ch : s) {
        const auto u = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') out += fmt::format("\\{}", ch);
        else if (u < 0x20 || u == 0x7f) out += fmt::format("\\u{:04X}", static_cast<unsigned>(u));
        else out += ch;
    }
    return out + "\"";
}

}  // namespace

std::string level_text(const Factor& f, double value) {
    if (!f.categorical()) return f.integer ? fmt::format("{}", std::llround(value)) : fmt::format("{}", value);
    const auto i = static_cast<std::size_t>(std::llround(value));
    return i < f.categories.size() ? f.categories[i] : std::string();
}

std::string factor_override(const Factor& f, double value) {
    const std::string text = level_text(f, value);
    return fmt::format("{}={}", f.key, f.type == Factor::Type::string ? toml_string(text) : text);
}

int category_index(Factor& f, const std::string& text) {
    for (std::size_t i = 0; i < f.categories.size(); ++i)
        if (f.categories[i] == text) return static_cast<int>(i);
    f.categories.push_back(text);
    return static_cast<int>(f.categories.size()) - 1;
}

}  // namespace rheo::study
