// libFuzzer target: MovingAI .map files, read at 0.5 m per character and checked against the
// planning grid size (load_source_grid, as every command that takes --map does).
#include "coexplore/map/source_grid.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = coex::fuzz::write_input("input.map", data, size);
    coex::MapOptions options;
    options.map_resolution_m = 0.5;
    return coex::fuzz::expect_map_or_input_error([&] { (void)coex::load_source_grid(path, options); });
}
