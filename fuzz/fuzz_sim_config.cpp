// libFuzzer target: the configuration YAML of `coexplore run` (configs/paper.yaml), loaded and
// validated as run does.
#include "coexplore/sim/sim_config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = coex::fuzz::write_input("input.yaml", data, size);
    return coex::fuzz::expect_map_or_input_error([&] {
        const coex::SimConfig config = coex::load_sim_config(path);
        coex::validate(config.for_world("outdoor"), path);
    });
}
