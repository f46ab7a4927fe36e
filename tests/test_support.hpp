#pragma once
// Helpers for the tests: paths of the test data and temporary folders.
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

}  // namespace coex::test

#include <unistd.h>
