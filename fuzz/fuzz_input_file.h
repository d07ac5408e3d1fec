// fuzz_input_file.h: fuzz targets for readers that take a path. The input bytes are written to
// one scratch file per process (in /dev/shm when it exists) and the reader opens that file.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace rheo::fuzz {

inline std::string scratch_file(const char* ext, const std::uint8_t* data, std::size_t size) {
    static const std::string dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    const std::string path = dir + "/rheodem_fuzz_" + std::to_string(::getpid()) + ext;
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        if (size) std::fwrite(data, 1, size, f);
        std::fclose(f);
    }
    return path;
}

}  // namespace rheo::fuzz
