// atomic_file.h: files that exist only when complete. Every output is written to a temporary
// ("<name>.tmp", or "<name>.tmp.<pid>" for write_file_atomic) and renamed into place, so a
// reader (or a resumed study) never sees half a file.
#pragma once

#include <fstream>
#include <string>

namespace rheo {

// Writes `content` to `path` atomically (via "<path>.tmp.<pid>", so concurrent writers of the
// same file do not collide). Throws std::runtime_error on an I/O failure.
void write_file_atomic(const std::string& path, const std::string& content);

// A stream into "<path>.tmp" that commit() renames to `path`. Without commit() (an exception,
// a crash) the final name never appears.
//
// Resuming (docs/reliability.md): checkpoint_offset() flushes and returns the bytes written so
// far; AtomicOutput(path, offset) reopens "<path>.tmp" (or `path` itself, if an interrupted run
// had committed it) cut back to `offset` bytes and appends from there. A file shorter than
// `offset` is an InputError (the run directory does not belong to the checkpoint).
class AtomicOutput {
public:
    explicit AtomicOutput(std::string path, long long resume_offset = -1);
    long long checkpoint_offset();
    std::ofstream& stream() { return out_; }
    void commit();
    const std::string& path() const { return path_; }

private:
    std::string path_, tmp_;
    std::ofstream out_;
};

}  // namespace rheo
