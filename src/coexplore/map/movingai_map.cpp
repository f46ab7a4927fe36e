#include "coexplore/map/movingai_map.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// Splits into lines, accepting LF and CRLF endings.
std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(std::move(line));
        start = end + 1;
    }
    return lines;
}

int header_value(const std::vector<std::string>& lines, std::size_t k, const std::string& key, const std::string& path) {
    if (k >= lines.size()) throw InputError(path, static_cast<int>(k) + 1, "bad header: missing '" + key + " N'");
    std::istringstream in(lines[k]);
    std::string word;
    long value = -1;
    if (!(in >> word) || word != key || !(in >> value) || value <= 0 || value > 100000)
        throw InputError(path, static_cast<int>(k) + 1, "bad header: expected '" + key + " N' with N > 0");
    return static_cast<int>(value);
}

}  // namespace

SourceGrid load_movingai_map(const std::string& path, double resolution_m) {
    if (!(resolution_m > 0.0)) throw InputError(path, 0, "a MovingAI map needs --map-resolution > 0 (metres per character)");
    const std::vector<std::string> lines = split_lines(read_file(path));
    // The benchmark's maps are all "type octile" (8-connected, diagonal cost sqrt 2); other types
    // (hexagonal grids, for one) would be read as something they are not.
    if (lines.empty() || lines[0].rfind("type", 0) != 0) throw InputError(path, 1, "bad header: expected 'type octile'");
    {
        std::istringstream in(lines[0]);
        std::string word, type, rest;
        in >> word >> type;
        if (type != "octile" || (in >> rest))
            throw InputError(path, 1, "unsupported map type '" + lines[0].substr(std::min<std::size_t>(5, lines[0].size())) + "' (expected 'type octile')");
    }
    const int height = header_value(lines, 1, "height", path);
    const int width = header_value(lines, 2, "width", path);
    if (lines.size() < 4 || lines[3] != "map") throw InputError(path, 4, "bad header: expected 'map'");
    require_grid_size(width, height, path, 2, "map");
    if (lines.size() < 4 + static_cast<std::size_t>(height))
        throw InputError(path, static_cast<int>(lines.size()) + 1, "truncated map: expected " + std::to_string(height) + " rows");

    SourceGrid grid;
    grid.name = std::filesystem::path(path).stem().string();
    grid.geometry = GridGeometry{width, height, resolution_m, 0.0, 0.0};
    grid.cells.resize(static_cast<std::size_t>(grid.geometry.size()));
    for (int row = 0; row < height; ++row) {
        const std::size_t k = 4 + static_cast<std::size_t>(row);
        const int line_no = static_cast<int>(k) + 1;
        if (k >= lines.size()) throw InputError(path, line_no, "truncated map: expected " + std::to_string(height) + " rows");
        const std::string& line = lines[k];
        if (static_cast<int>(line.size()) != width)
            throw InputError(path, line_no, "row has " + std::to_string(line.size()) + " characters, expected " + std::to_string(width));
        const int y = height - 1 - row;  // first row is the largest y
        for (int x = 0; x < width; ++x) {
            SourceCell c;
            switch (line[x]) {
                case '.': case 'G': case 'S': c = SourceCell::Free; break;
                case '@': case 'O': case 'T': case 'W': c = SourceCell::Occupied; break;
                default:
                    throw InputError(path, line_no, std::string("unexpected character '") + line[x] + "' in column " + std::to_string(x + 1));
            }
            grid.cells[grid.geometry.index(x, y)] = c;
        }
    }
    for (std::size_t k = 4 + height; k < lines.size(); ++k)
        if (!lines[k].empty()) throw InputError(path, static_cast<int>(k) + 1, "extra content after the last map row");
    return grid;
}

}  // namespace coex
