// libFuzzer target: PGM images (P5 binary, P2 ASCII, 8 and 16 bit, comments in the header).
#include "coexplore/map/grey_image.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = coex::fuzz::write_input("input.pgm", data, size);
    return coex::fuzz::expect_map_or_input_error([&] { (void)coex::read_pgm(path); });
}
