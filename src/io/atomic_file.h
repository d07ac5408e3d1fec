// atomic_file.h: files that exist only when complete. Every output is written to
// "<name>.tmp" and renamed into place, so a reader (or a resumed study) never sees half a file.
#pragma once

#include <fstream>
#include <string>

namespace rheo {

// Writes `content` to `path` atomically. Throws std::runtime_error on an I/O failure.
void write_file_atomic(const std::string& path, const std::string& content);

// A stream into "<path>.tmp" that commit() renames to `path`. Without commit() (an exception,
// a crash) the final name never appears.
class AtomicOutput {
public:
    explicit AtomicOutput(std::string path);
    std::ofstream& stream() { return out_; }
    void commit();
    const std::string& path() const { return path_; }

private:
    std::string path_, tmp_;
    std::ofstream out_;
};

}  // namespace rheo
