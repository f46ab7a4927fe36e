// libFuzzer target: PNG images of any colour type, reduced to grey as map_server does.
#include "coexplore/map/grey_image.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = coex::fuzz::write_input("input.png", data, size);
    return coex::fuzz::expect_map_or_input_error([&] { (void)coex::read_png_grey(path); });
}
