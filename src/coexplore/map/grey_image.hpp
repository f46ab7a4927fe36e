#pragma once
// 8-bit grey images: reading PGM (P5 and P2, comments in the header) and PNG (any colour type,
// reduced to the mean of the colour channels as ROS map_server does), writing PGM (P5).
#include <cstdint>
#include <string>
#include <vector>

namespace coex {

struct GreyImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  ///< row-major, row 0 at the top of the image
    std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/// Reads a PGM or PNG file, chosen by the file's magic bytes. Throws InputError naming the
/// file (and the header line for PGM) on any malformed or truncated content.
GreyImage read_grey_image(const std::string& path);
GreyImage read_pgm(const std::string& path);
GreyImage read_png_grey(const std::string& path);

/// Writes a binary PGM (P5) atomically (temporary file, then rename).
void write_pgm(const std::string& path, const GreyImage& image, const std::string& comment = "");

}  // namespace coex
