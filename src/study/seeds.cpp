// seeds.cpp: see seeds.h.
#include "study/seeds.h"

#include "core/rng.h"

namespace rheo::study {

std::uint64_t derive_seed(std::uint64_t master, std::uint64_t stream, std::uint64_t replicate) {
    std::uint64_t s = master;
    const std::uint64_t a = splitmix64(s);
    s = a ^ stream;
    const std::uint64_t b = splitmix64(s);
    s = b ^ replicate;
    const std::uint64_t c = splitmix64(s);
    return c >> 11;
}

}  // namespace rheo::study
