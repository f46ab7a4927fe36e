// libFuzzer target: ROS map_server YAML files (with our height extension). The images they name
// are written once beside the input under the names the seed corpus uses (map.pgm, depot.pgm,
// good.pgm, ...), so the fuzzer reaches the code after the YAML: thresholds, modes, heights and
// the planning grid size check of load_source_grid.
#include <string>
#include <vector>

#include "coexplore/map/source_grid.hpp"
#include "fuzz_support.hpp"

namespace {

void write_images() {
    std::string pgm = "P5\n# fuzz\n8 8\n255\n";
    for (int k = 0; k < 64; ++k) pgm += static_cast<char>(k % 3 == 0 ? 0 : (k % 3 == 1 ? 254 : 205));
    for (const char* name : {"map.pgm", "image.pgm", "good.pgm", "depot.pgm", "smoothers_world.pgm", "heights.pgm", "w.pgm"})
        coex::fuzz::write_input(name, pgm);
    coex::fuzz::write_input("ascii.pgm", "P2\n2 2\n255\n0 254\n205 254\n");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool images = (write_images(), true);
    (void)images;
    const std::string path = coex::fuzz::write_input("input.yaml", data, size);
    const coex::MapOptions options;
    return coex::fuzz::expect_map_or_input_error([&] { (void)coex::load_source_grid(path, options); });
}
