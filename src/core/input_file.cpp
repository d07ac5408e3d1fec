// input_file.cpp: see input_file.h.
#include "core/input_file.h"

#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace rheo {

namespace {

const char* kind_of(mode_t m) {
    if (S_ISDIR(m)) return "a directory";
    if (S_ISFIFO(m)) return "a FIFO (named pipe)";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

}  // namespace

void require_regular_file(const std::string& path, const std::string& what) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return;  // missing: the reader says "cannot open"
    if (S_ISREG(st.st_mode)) return;
    throw InputError(path + ": " + what + " is " + kind_of(st.st_mode) +
                     ": give a regular file (a FIFO would block the reader, a device or directory is "
                     "never a " + what + ")");
}

std::optional<std::string> read_whole_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string read_input_file(const std::string& path, const std::string& what) {
    require_regular_file(path, what);
    std::optional<std::string> text = read_whole_file(path);
    if (!text) throw InputError(path + ": cannot open the " + what);
    return std::move(*text);
}

}  // namespace rheo
