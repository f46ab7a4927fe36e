// The map picture (Canvas) on hand-made grids: painted cells come back from the PNG file as
// the pixels they were painted, the image is the canvas's size.
#include "coexplore/report/canvas.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../test_support.hpp"

namespace coex {
namespace {

struct Decoded {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    const unsigned char* at(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

Decoded decode(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    Decoded out;
    if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) return out;
    png.format = PNG_FORMAT_RGB;
    out.rgb.resize(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, out.rgb.data(), 0, nullptr)) {
        png_image_free(&png);
        out.rgb.clear();
        return out;
    }
    out.width = static_cast<int>(png.width);
    out.height = static_cast<int>(png.height);
    return out;
}

TEST(Canvas, WritePngGivesBackThePaintedPixels) {
    // 7 x 5 cells of 3 pixels and a margin of 2: white, one cell red, one blue half over white,
    // one black; row 0 of the image is the grid's top row.
    const GridGeometry g{7, 5, 0.1, 0.0, 0.0};
    Canvas canvas(g, 3, 2);
    canvas.cell(g.index(0, 0), {1, 0, 0});
    canvas.cell(g.index(6, 4), {0, 0, 1}, 0.5);
    canvas.cell(g.index(3, 2), {0, 0, 0});
    const test::TempDir dir;
    canvas.write_png(dir.file("map.png"));
    const Decoded d = decode(dir.file("map.png"));
    ASSERT_EQ(d.width, canvas.width_px());
    ASSERT_EQ(d.height, canvas.height_px());
    ASSERT_EQ(d.width, 7 * 3 + 4);
    auto pixel_of_cell = [&](int x, int y, int dx, int dy) { return d.at(2 + x * 3 + dx, 2 + (g.height - 1 - y) * 3 + dy); };
    for (int dy = 0; dy < 3; ++dy)
        for (int dx = 0; dx < 3; ++dx) {
            const unsigned char* red = pixel_of_cell(0, 0, dx, dy);
            EXPECT_EQ(red[0], 255);
            EXPECT_EQ(red[1], 0);
            EXPECT_EQ(red[2], 0);
            const unsigned char* black = pixel_of_cell(3, 2, dx, dy);
            EXPECT_EQ(black[0] + black[1] + black[2], 0);
            const unsigned char* half = pixel_of_cell(6, 4, dx, dy);
            EXPECT_NEAR(half[0], 128, 1);  // blue at 0.5 over white
            EXPECT_NEAR(half[1], 128, 1);
            EXPECT_EQ(half[2], 255);
        }
    const unsigned char* corner = d.at(0, 0);  // the margin, white
    EXPECT_EQ(corner[0] + corner[1] + corner[2], 3 * 255);
    const unsigned char* white = pixel_of_cell(1, 1, 1, 1);
    EXPECT_EQ(white[0] + white[1] + white[2], 3 * 255);
}

TEST(Canvas, APathThatCannotBeWrittenIsAnError) {
    Canvas canvas(GridGeometry{4, 4, 0.1, 0.0, 0.0}, 1);
    EXPECT_ANY_THROW(canvas.write_png("/nonexistent-dir/x/map.png"));
}

}  // namespace
}  // namespace coex
