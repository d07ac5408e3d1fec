// seeds.h: the fill seed of every case of a study, a pure function of the study's master seed,
// the design point and the replicate (docs/studies.md "Seeds"). Never of a thread, rank, job
// slot or run order, so a study gives the same cases on a laptop, on 64 MPI ranks or resumed.
#pragma once

#include <cstdint>

namespace rheo::study {

// seed = splitmix64 chain over (master, stream, replicate), truncated to 53 bits so that it is
// exact in JSON, CSV and TOML (a non-negative int64):
//   s = master;  a = splitmix64(s)            (s advances by the golden-ratio increment)
//   s = a ^ stream;     b = splitmix64(s)
//   s = b ^ replicate;  c = splitmix64(s)
//   seed = c >> 11
// `stream` is the design point index for `seeds = "per-point"` and 0 for the default
// `seeds = "common"` (common random numbers: every point of replicate r fills the same bed).
std::uint64_t derive_seed(std::uint64_t master, std::uint64_t stream, std::uint64_t replicate);

}  // namespace rheo::study
