// atomic_file.cpp: see atomic_file.h.
#include "io/atomic_file.h"

#include <cstdio>
#include <stdexcept>

namespace rheo {

void write_file_atomic(const std::string& path, const std::string& content) {
    AtomicOutput out(path);
    out.stream() << content;
    out.commit();
}

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write " + tmp_);
}

void AtomicOutput::commit() {
    out_.flush();
    if (!out_) throw std::runtime_error("write failed: " + tmp_);
    out_.close();
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
        throw std::runtime_error("cannot rename " + tmp_ + " to " + path_);
}

}  // namespace rheo
