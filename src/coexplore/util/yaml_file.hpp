#pragma once
// Reading a YAML file with errors that name the file and the line.
#include <yaml-cpp/yaml.h>

#include <string>

namespace coex {

/// Parses the file; throws InputError "FILE: no such file" or "FILE:LINE: YAML syntax error: ...".
YAML::Node load_yaml_file(const std::string& path);

}  // namespace coex
