// design_fractional.cpp: two-level fractional factorial designs 2^(k-p) from generators, with
// the defining relation and the resolution (Box, Hunter & Hunter, "Statistics for
// Experimenters", ch. 6).
#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "core/error.h"
#include "stats/design.h"

namespace rheo::stats {

namespace {

// A word of the defining relation: the set of its letters as a bit mask, and its sign.
struct Word {
    unsigned mask = 0;
    int sign = 1;
};

std::string word_text(const Word& w) {
    std::string s = w.sign < 0 ? "-" : "";
    for (int b = 0; b < 26; ++b)
        if (w.mask & (1u << b)) s += static_cast<char>('A' + b);
    return s;
}

}  // namespace

FractionalDesign fractional_factorial(int k, const std::vector<std::string>& generators,
                                      const std::string& where) {
    if (k < 2 || k > 26)
        throw InputError(fmt::format("{}: a fractional factorial needs 2 to 26 factors, got {}", where, k));
    const int p = static_cast<int>(generators.size());
    if (p >= k)
        throw InputError(fmt::format("{}: {} generators for {} factors: at most {} (k - 1)", where, p, k, k - 1));
    // Parse "D=ABC" / "D = -A B C": the generated letter, the sign and the base letters.
    std::vector<int> generated(k, -1);   // generator index of each generated factor
    std::vector<Word> gen_words;         // generated letter included: I = D*ABC
    std::vector<int> gen_factor;         // the factor each generator defines
    for (int g = 0; g < p; ++g) {
        std::string t;
        for (char c : generators[g])
            if (c != ' ') t += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        const auto eq = t.find('=');
        auto bad = [&](const std::string& why) {
            throw InputError(fmt::format("{}: generator \"{}\": {} (write e.g. \"D=ABC\" or \"E=-ABD\"; "
                                         "factors are A, B, C, ... in [[factors]] order)",
                                         where, generators[g], why));
        };
        if (eq != 1 || t.size() < 3) bad("expected one letter, '=', then a product of letters");
        const int lhs = t[0] - 'A';
        if (lhs < 0 || lhs >= k) bad(fmt::format("'{}' is not one of the {} factors", t[0], k));
        if (generated[lhs] >= 0) bad(fmt::format("factor {} is generated twice", t[0]));
        generated[lhs] = g;
        gen_factor.push_back(lhs);
        Word w;
        std::size_t i = 2;
        if (t[i] == '-') { w.sign = -1; ++i; }
        if (i >= t.size()) bad("empty product");
        for (; i < t.size(); ++i) {
            const int b = t[i] - 'A';
            if (b < 0 || b >= k) bad(fmt::format("'{}' is not one of the {} factors", t[i], k));
            if (w.mask & (1u << b)) bad(fmt::format("letter {} repeated", t[i]));
            w.mask |= 1u << b;
        }
        if (w.mask & (1u << lhs)) bad("the generated factor appears on the right");
        if (__builtin_popcount(w.mask) < 2)
            bad("the product needs at least two base factors (one would alias two main effects)");
        w.mask |= 1u << lhs;
        gen_words.push_back(w);
    }
    for (int g = 0; g < p; ++g)
        for (int b = 0; b < k; ++b)
            if ((gen_words[g].mask & (1u << b)) && generated[b] >= 0 && b != gen_factor[g])
                throw InputError(fmt::format("{}: generator \"{}\": {} is itself a generated factor; "
                                             "write products of base factors only", where, generators[g],
                                             static_cast<char>('A' + b)));
    std::vector<int> base;
    for (int b = 0; b < k; ++b)
        if (generated[b] < 0) base.push_back(b);

    FractionalDesign d;
    const std::size_t runs = std::size_t{1} << base.size();
    for (std::size_t r = 0; r < runs; ++r) {
        std::vector<int> row(k, 1);
        for (std::size_t j = 0; j < base.size(); ++j) row[base[j]] = (r >> j) & 1 ? 1 : -1;
        for (int g = 0; g < p; ++g) {
            int v = gen_words[g].sign;
            for (int b = 0; b < k; ++b)
                if (b != gen_factor[g] && (gen_words[g].mask & (1u << b))) v *= row[b];
            row[gen_factor[g]] = v;
        }
        d.signs.push_back(row);
    }
    // Defining relation: every product of a non-empty subset of the generator words.
    std::vector<Word> words;
    for (unsigned s = 1; s < (1u << p); ++s) {
        Word w;
        for (int g = 0; g < p; ++g)
            if (s & (1u << g)) {
                w.mask ^= gen_words[g].mask;
                w.sign *= gen_words[g].sign;
            }
        words.push_back(w);
    }
    std::sort(words.begin(), words.end(), [](const Word& a, const Word& b) {
        const int la = __builtin_popcount(a.mask), lb = __builtin_popcount(b.mask);
        return la != lb ? la < lb : a.mask < b.mask;
    });
    for (const auto& w : words) d.defining_relation.push_back(word_text(w));
    d.resolution = words.empty() ? 0 : __builtin_popcount(words.front().mask);
    return d;
}

}  // namespace rheo::stats
