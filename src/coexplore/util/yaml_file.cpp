#include "coexplore/util/yaml_file.hpp"

#include "coexplore/util/error.hpp"

namespace coex {

YAML::Node load_yaml_file(const std::string& path) {
    try {
        return YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
        throw InputError(path, 0, "no such file");
    } catch (const YAML::Exception& e) {
        throw InputError(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
    }
}

}  // namespace coex
