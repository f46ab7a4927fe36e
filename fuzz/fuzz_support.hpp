#pragma once
// Shared by the libFuzzer targets: the loaders read files, so each input is written to a file in
// a folder of this process (in /dev/shm when there is one) and loaded from there, as a user's
// file would be. An InputError is the expected answer to a malformed file; anything else that
// leaves the loader (another exception, a crash, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "coexplore/util/error.hpp"

namespace coex::fuzz {

/// The folder of this process, created on first use.
inline const std::filesystem::path& work_dir() {
    static const std::filesystem::path dir = [] {
        const std::filesystem::path base = std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                                                      : std::filesystem::temp_directory_path();
        std::filesystem::path d = base / ("coexplore_fuzz_" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

/// Writes bytes to NAME in the folder of this process and returns its path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
    const std::string path = (work_dir() / name).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

inline std::string write_input(const std::string& name, const std::string& text) {
    return write_input(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

/// Runs the loader on the input; a malformed input must end in InputError, nothing else.
template <typename Load>
int expect_map_or_input_error(Load&& load) {
    try {
        load();
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace coex::fuzz
