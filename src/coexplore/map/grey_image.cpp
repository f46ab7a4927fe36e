#include "coexplore/map/grey_image.hpp"

#include <png.h>

#include <cctype>
#include <cstdio>

#include "coexplore/map/grid.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// Reads whitespace-separated header tokens of a PGM, skipping '#' comments, tracking lines.
class PgmHeaderReader {
public:
    PgmHeaderReader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

    int next_int(const char* what) {
        skip_space_and_comments();
        if (pos_ >= bytes_.size() || !std::isdigit(static_cast<unsigned char>(bytes_[pos_])))
            throw InputError(path_, line_, std::string("bad PGM header: expected ") + what);
        long value = 0;
        while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
            value = value * 10 + (bytes_[pos_] - '0');
            if (value > 1000000) throw InputError(path_, line_, std::string("bad PGM header: ") + what + " too large");
            ++pos_;
        }
        return static_cast<int>(value);
    }
    // After maxval exactly one whitespace character precedes the binary raster.
    void skip_single_whitespace() {
        if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
            throw InputError(path_, line_, "bad PGM header: expected whitespace after maxval");
        ++pos_;
    }
    std::size_t pos() const { return pos_; }
    void set_pos(std::size_t p) { pos_ = p; }
    int line() const { return line_; }
    void skip_space_and_comments() {
        while (pos_ < bytes_.size()) {
            const char c = bytes_[pos_];
            if (c == '#') {
                while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                if (c == '\n') ++line_;
                ++pos_;
            } else {
                return;
            }
        }
    }

private:
    const std::string& path_;
    const std::string& bytes_;
    std::size_t pos_ = 2;
    int line_ = 1;
};

std::uint8_t scale_to_8bit(int value, int maxval) {
    if (maxval == 255) return static_cast<std::uint8_t>(value);
    return static_cast<std::uint8_t>((value * 255 + maxval / 2) / maxval);
}

GreyImage decode_pgm(const std::string& path, const std::string& bytes) {
    if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2'))
        throw InputError(path, 1, "not a PGM file (expected magic P5 or P2)");
    const bool binary = bytes[1] == '5';
    PgmHeaderReader header(path, bytes);
    GreyImage image;
    image.width = header.next_int("width");
    image.height = header.next_int("height");
    const int maxval = header.next_int("maxval");
    if (image.width <= 0 || image.height <= 0) throw InputError(path, header.line(), "bad PGM header: zero image size");
    if (maxval <= 0 || maxval > 65535) throw InputError(path, header.line(), "bad PGM header: maxval must be 1..65535");
    require_grid_size(image.width, image.height, path, header.line(), "PGM image");
    const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
    if (binary) {
        header.skip_single_whitespace();
        const std::size_t bytes_per = maxval > 255 ? 2 : 1;
        const std::size_t need = count * bytes_per;
        const std::size_t have = bytes.size() - header.pos();
        if (have < need)
            throw InputError(path, header.line(),
                             "truncated image: expected " + std::to_string(need) + " bytes of pixels, found " + std::to_string(have));
        image.pixels.resize(count);
        const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + header.pos());
        for (std::size_t k = 0; k < count; ++k) {
            const int v = bytes_per == 2 ? (data[2 * k] << 8) | data[2 * k + 1] : data[k];
            if (v > maxval) throw InputError(path, 0, "pixel value above maxval");
            image.pixels[k] = scale_to_8bit(v, maxval);
        }
    } else {
        // Each ASCII pixel takes at least one digit and one separator: a header that claims more
        // pixels than the file can hold is truncated, and is refused before allocating.
        if (count > (bytes.size() - header.pos() + 1) / 2)
            throw InputError(path, header.line(),
                             "truncated image: expected " + std::to_string(count) + " pixels, the file is too short for them");
        image.pixels.resize(count);
        for (std::size_t k = 0; k < count; ++k) {
            header.skip_space_and_comments();
            if (header.pos() >= bytes.size())
                throw InputError(path, header.line(),
                                 "truncated image: expected " + std::to_string(count) + " pixels, found " + std::to_string(k));
            const int v = header.next_int("pixel value");
            if (v > maxval) throw InputError(path, header.line(), "pixel value above maxval");
            image.pixels[k] = scale_to_8bit(v, maxval);
        }
    }
    return image;
}

GreyImage decode_png(const std::string& path, const std::string& bytes) {
    if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
        throw InputError(path, 0, "not a PNG file");
    // libpng's simplified API reports errors through the png_image struct (no longjmp here).
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
        throw InputError(path, 0, std::string("bad PNG: ") + png.message);
    try {
        require_grid_size(png.width, png.height, path, 0, "PNG image");
    } catch (const InputError&) {
        png_image_free(&png);
        throw;
    }
    png.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
        const std::string message = png.message;
        png_image_free(&png);
        throw InputError(path, 0, "bad PNG: " + message);
    }
    GreyImage image;
    image.width = static_cast<int>(png.width);
    image.height = static_cast<int>(png.height);
    image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
    for (std::size_t k = 0; k < image.pixels.size(); ++k) {
        const int sum = rgba[4 * k] + rgba[4 * k + 1] + rgba[4 * k + 2];
        image.pixels[k] = static_cast<std::uint8_t>(sum / 3);  // map_server: mean of the channels
    }
    return image;
}

}  // namespace

GreyImage read_pgm(const std::string& path) { return decode_pgm(path, read_file(path)); }

GreyImage read_png_grey(const std::string& path) { return decode_png(path, read_file(path)); }

GreyImage read_grey_image(const std::string& path) {
    const std::string bytes = read_file(path);
    if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x89 && bytes[1] == 'P') return decode_png(path, bytes);
    if (bytes.size() >= 2 && bytes[0] == 'P') return decode_pgm(path, bytes);
    throw InputError(path, 1, "unsupported image format (expected PGM P5/P2 or PNG)");
}

void write_pgm(const std::string& path, const GreyImage& image, const std::string& comment) {
    std::string out = "P5\n";
    if (!comment.empty()) out += "# " + comment + "\n";
    out += std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
    out.append(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size());
    write_file_atomically(path, out);
}

}  // namespace coex
