#pragma once
// Errors at the boundary of the library (files, configs, command line).
#include <stdexcept>
#include <string>

namespace coex {

/// Bad input from a file, a config or the command line. The message names the file and,
/// where there is one, the line: "FILE:LINE: what was expected".
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
    InputError(const std::string& file, int line, const std::string& what);
};

/// Violated precondition inside the core (a programming error by the caller).
class PreconditionError : public std::logic_error {
public:
    explicit PreconditionError(const std::string& message) : std::logic_error(message) {}
};

inline void require(bool condition, const char* message) {
    if (!condition) throw PreconditionError(message);
}

}  // namespace coex
