// atomic_file.cpp: see atomic_file.h.
#include "io/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.h"

namespace rheo {

// The temporary name carries the process id: several processes may write the same whole file
// at once (the shards of a study all write its study.json, with the same content), and each
// must rename its own complete copy; the last rename wins. (AtomicOutput keeps "<path>.tmp":
// its streams are resumed from that name and have one writer.)
void write_file_atomic(const std::string& path, const std::string& content) {
    const std::string tmp = fmt::format("{}.tmp.{}", path, static_cast<long>(::getpid()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        out << content;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw std::runtime_error("write failed: " + tmp);
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot rename " + tmp + " to " + path);
    }
}

AtomicOutput::AtomicOutput(std::string path, long long resume_offset)
    : path_(std::move(path)), tmp_(path_ + ".tmp") {
    if (resume_offset < 0) {
        out_.open(tmp_, std::ios::binary | std::ios::trunc);
        if (!out_) throw std::runtime_error("cannot write " + tmp_);
        return;
    }
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(tmp_, ec) && fs::exists(path_, ec)) fs::rename(path_, tmp_, ec);
    const auto size = fs::exists(tmp_, ec) ? fs::file_size(tmp_, ec) : 0;
    if (ec || !fs::exists(tmp_) || size < static_cast<std::uintmax_t>(resume_offset))
        throw InputError(fmt::format("{}: cannot resume: {} bytes were written before the checkpoint, "
                                     "the file has {} (it is missing or belongs to another run)",
                                     tmp_, resume_offset, ec ? 0 : size));
    fs::resize_file(tmp_, static_cast<std::uintmax_t>(resume_offset), ec);
    if (ec) throw std::runtime_error("cannot truncate " + tmp_ + ": " + ec.message());
    out_.open(tmp_, std::ios::binary | std::ios::app);
    if (!out_) throw std::runtime_error("cannot write " + tmp_);
}

long long AtomicOutput::checkpoint_offset() {
    out_.flush();
    if (!out_) throw std::runtime_error("write failed: " + tmp_);
    return static_cast<long long>(out_.tellp());
}

void AtomicOutput::commit() {
    out_.flush();
    if (!out_) throw std::runtime_error("write failed: " + tmp_);
    out_.close();
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
        throw std::runtime_error("cannot rename " + tmp_ + " to " + path_);
}

}  // namespace rheo
