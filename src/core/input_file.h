// input_file.h: every file the user names (case file, --from-bed bed, particle files, STL meshes,
// clump template CSVs, study files) is checked here before it is opened: it must be a regular
// file. A FIFO would block the reader forever, a directory or a device is never meant.
#pragma once

#include <optional>
#include <string>

namespace rheo {

// Throws InputError "<path>: <what> is a FIFO / a directory / ... : give a regular file" when
// `path` exists and is not a regular file (after following symbolic links). A missing file is
// left to the reader (its own "cannot open" message). Never opens the file.
void require_regular_file(const std::string& path, const std::string& what = "the input");

// The whole of the file at `path` (bytes as they are); nullopt when it cannot be opened.
std::optional<std::string> read_whole_file(const std::string& path);

// A file the user names, whole: require_regular_file, then InputError "<path>: cannot open the
// <what>" when it cannot be opened.
std::string read_input_file(const std::string& path, const std::string& what);

}  // namespace rheo
