#include "coexplore/util/error.hpp"

namespace coex {

namespace {
std::string located(const std::string& file, int line, const std::string& what) {
    std::string message = file;
    if (line > 0) {
        message += ':';
        message += std::to_string(line);
    }
    message += ": ";
    message += what;
    return message;
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(located(file, line, what)) {}

}  // namespace coex
