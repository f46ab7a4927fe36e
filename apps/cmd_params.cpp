// coexplore params: the configuration reference (every key of --config with its unit, default,
// range and meaning), as a Markdown table; the README's table is this output.
#include <iostream>

#include "commands.hpp"
#include "coexplore/sim/sim_config.hpp"

namespace coex::cli {

void register_params(CLI::App& app) {
    auto* cmd = app.add_subcommand("params", "print every key of the --config YAML with its unit, default, range and meaning (Markdown)");
    cmd->callback([] { std::cout << config_reference_markdown(); });
}

}  // namespace coex::cli
