// checkpoint.h: versioned binary checkpoints of a run (docs/reliability.md).
//
// File layout (little-endian):
//   bytes 0-7    magic "RHEOCKPT"
//   bytes 8-11   u32 format version (kCheckpointFormat)
//   bytes 12-15  u32 byte-order mark 0x01020304
//   bytes 16-23  u64 payload size
//   bytes 24-31  u64 FNV-1a 64 checksum of the payload
//   payload      records (io/binary_io.h): rheodem_version, case_hash, kind, every State field
//                in the order of state/state_fields.h, then "driver": the run driver's own
//                records (loop counters, series and traverse accumulators, program cursor).
// The payload is streamed to "<path>.tmp" behind a placeholder header, which is written last
// (its size and checksum are known only then): no copy of the State is made in memory. The
// file is fsync'ed and renamed over `path`, so the previous
// checkpoint stays intact until the new one is complete (a SIGKILL at any moment leaves a valid
// checkpoint). Every reading problem is an InputError naming the file and what is wrong.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "io/binary_io.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

// 2: nbr.result records; 3: boundary_max_overlap; 4: pair_sum, wall_near; 5: the mesh bodies' drives
// (State::drives) in the state, the run loop's counters in the driver records; 6: the drives' servo
// records (model/motion.h ServoDrive)
inline constexpr std::uint32_t kCheckpointFormat = 6;

struct Checkpoint {
    std::string rheodem_version;
    std::uint64_t case_hash = 0;
    std::string kind;        // "run" (plain case) or "program" (FT4 program)
    State state;             // every field of state_fields.h; no per-thread scratch yet
    std::string driver;      // the driver's records, read with a ByteReader
};

// FNV-1a 64-bit hash.
std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h = 0xcbf29ce484222325ULL);

// Hash of the resolved case (manifest "config"), without run.threads (a resumed run may use
// another thread count: results do not depend on it).
std::uint64_t case_hash(const nlohmann::json& resolved);

std::string encode_checkpoint(std::uint64_t case_hash, const std::string& kind, const State& s,
                              const ByteWriter& driver);
// Writes atomically (streamed to tmp + fsync + rename); the bytes of encode_checkpoint. Throws
// IoError (the file and the system's reason) on an I/O failure, and removes the temporary.
void write_checkpoint(const std::string& path, std::uint64_t case_hash, const std::string& kind,
                      const State& s, const ByteWriter& driver);

// Decodes a checkpoint; `where` names it in messages. verify_checksum = false only for the
// fuzzer (to reach the record parser).
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& where,
                             bool verify_checksum = true);
Checkpoint read_checkpoint(const std::string& path);

// Checks that the loaded state fits the model (array sizes, indices in range) and returns it
// ready to step (per-thread scratch allocated). Throws InputError naming the field.
State restore_state(const Model& m, State loaded, const std::string& where);

}  // namespace rheo
