#include "coexplore/util/yaml_file.hpp"

#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

YAML::Node load_yaml_file(const std::string& path) {
    const std::string text = read_file(path);
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
    }
}

}  // namespace coex
