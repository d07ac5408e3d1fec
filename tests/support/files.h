// files.h: small file helpers shared by the tests that run the command line or write inputs.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rheo::test {

// A fresh, empty directory under the system temp directory, unique per process.
inline std::filesystem::path temp_dir(const std::string& name) {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("rheodem_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

// This test program's directory: temp_dir(name), made at the first call (a program uses one
// name; later calls return the same directory).
inline const std::filesystem::path& test_root(const std::string& name) {
    static const std::filesystem::path d = temp_dir(name);
    return d;
}

// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs `cmd` through the shell with stdout and stderr to `log_file` (its text in *log if
// given); returns the exit code, -1 if the process did not exit normally.
inline int shell(const std::string& cmd, const std::filesystem::path& log_file, std::string* log = nullptr) {
    const int rc = std::system((cmd + " > " + log_file.string() + " 2>&1").c_str());
    if (log) *log = slurp(log_file);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

#ifdef RHEODEM_EXE
// Writes DIR/NAME.toml with `text`, runs `rheodem run` on it into DIR/NAME with the `extra`
// arguments, stdout and stderr to DIR/NAME.log (returned in *log if given); returns the exit
// code, -1 if the process did not exit normally.
inline int run_case_cli(const std::filesystem::path& dir, const std::string& name, const std::string& text,
                        const std::string& extra, std::string* log = nullptr) {
    const std::filesystem::path c = dir / (name + ".toml");
    std::ofstream(c) << text;
    const std::string cmd = std::string(RHEODEM_EXE) + " run " + c.string() + " -o " + (dir / name).string() +
                            " " + extra + " > " + (dir / (name + ".log")).string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (log) *log = slurp(dir / (name + ".log"));
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
// Starts `rheodem args` in the background (stdout+stderr to `log`); returns its pid.
inline pid_t spawn_cli(const std::string& args, const std::filesystem::path& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const std::string cmd = std::string("exec ") + RHEODEM_EXE + " " + args + " > " + log.string() + " 2>&1";
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    return pid;
}

// Starts `sh -c cmd` in a process group of its own, so that killing the group (kill(-pid, ...))
// kills it and every process it started at once, as a lost node would. Returns the pid (-1 if
// fork failed).
inline pid_t spawn_group(const std::string& cmd) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setpgid(0, 0);
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    if (pid > 0) ::setpgid(pid, pid);
    return pid;
}

// Exit code of a child; -signal if it was killed by a signal.
inline int wait_exit(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

#endif

}  // namespace rheo::test
