#pragma once
// Writing files so that a failure never leaves a half-written output: content goes to a
// temporary file beside the target, which is renamed over it once complete.
#include <cstdint>
#include <string>
#include <string_view>

namespace coex {

/// Writes the bytes to path atomically. Throws InputError naming the path on failure.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// The largest file any loader reads (1 GiB): larger files fail before any byte is read.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{1} << 30;

/// Reads a whole file. Throws InputError naming the path when it is missing, a folder, larger
/// than kMaxInputFileBytes or cannot be read.
std::string read_file(const std::string& path);

}  // namespace coex
