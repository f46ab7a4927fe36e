#pragma once
// Helpers for the tests: paths of the test data, temporary folders, running the tool.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace coex::test {

inline std::string data_path(const std::string& relative) { return std::string(COEX_TEST_DATA_DIR) + "/" + relative; }

/// A fresh temporary folder, removed at the end of the test.
class TempDir {
public:
    TempDir() {
        static int counter = 0;
        path_ = std::filesystem::temp_directory_path() /
                ("coexplore_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

/// What the command-line tool printed (stdout and stderr) and its exit code (-1 if it did not exit).
struct CliResult {
    int code = -1;
    std::string output;
};

/// Runs `coexplore ARGS` through the shell.
inline CliResult run_cli(const std::string& args) {
    const std::string cmd = std::string(COEX_CLI_PATH) + " " + args + " 2>&1";
    CliResult r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace coex::test

#include <unistd.h>
