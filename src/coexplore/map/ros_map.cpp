#include "coexplore/map/ros_map.hpp"

#include <yaml-cpp/yaml.h>

#include "coexplore/util/yaml_file.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "coexplore/map/grey_image.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

YAML::Node required(const YAML::Node& root, const std::string& key, const std::string& path) {
    const YAML::Node node = root[key];
    if (!node.IsDefined() || node.IsNull()) throw InputError(path, 0, "missing YAML key '" + key + "'");
    return node;
}

template <typename T>
T scalar(const YAML::Node& node, const std::string& key, const std::string& path, const char* expected) {
    try {
        return node.as<T>();
    } catch (const YAML::Exception&) {
        throw InputError(path, node.Mark().line + 1, "key '" + key + "': expected " + expected);
    }
}

bool parse_negate(const YAML::Node& node, const std::string& path) {
    // map_server accepts 0/1; we also accept true/false.
    try {
        return node.as<int>() != 0;
    } catch (const YAML::Exception&) {
        return scalar<bool>(node, "negate", path, "0, 1, true or false");
    }
}

std::string resolve_relative(const std::string& yaml_path, const std::string& file) {
    const std::filesystem::path p(file);
    if (p.is_absolute()) return file;
    return (std::filesystem::path(yaml_path).parent_path() / p).string();
}

}  // namespace

SourceCell classify_grey(int grey, bool negate, double occupied_thresh, double free_thresh) {
    const double p = negate ? grey / 255.0 : (255.0 - grey) / 255.0;
    if (p > occupied_thresh) return SourceCell::Occupied;
    if (p < free_thresh) return SourceCell::Free;
    return SourceCell::Unknown;
}

SourceGrid load_ros_map(const std::string& yaml_path) {
    const YAML::Node root = load_yaml_file(yaml_path);
    if (!root.IsMap()) throw InputError(yaml_path, 1, "expected a YAML mapping of map_server keys");

    const std::string image_name = scalar<std::string>(required(root, "image", yaml_path), "image", yaml_path, "a file name");
    const YAML::Node res_node = required(root, "resolution", yaml_path);
    const double resolution = scalar<double>(res_node, "resolution", yaml_path, "a number");
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw InputError(yaml_path, res_node.Mark().line + 1, "key 'resolution': must be positive");
    const YAML::Node origin = required(root, "origin", yaml_path);
    if (!origin.IsSequence() || origin.size() != 3)
        throw InputError(yaml_path, origin.Mark().line + 1, "key 'origin': expected [x, y, yaw]");
    const double ox = scalar<double>(origin[0], "origin", yaml_path, "a number");
    const double oy = scalar<double>(origin[1], "origin", yaml_path, "a number");
    const double yaw = scalar<double>(origin[2], "origin", yaml_path, "a number");
    if (!std::isfinite(ox) || !std::isfinite(oy) || !std::isfinite(yaw))
        throw InputError(yaml_path, origin.Mark().line + 1, "key 'origin': expected finite numbers");
    if (!(std::abs(yaw) <= 1e-9)) throw InputError(yaml_path, origin.Mark().line + 1, "key 'origin': rotated maps (yaw != 0) are not supported");
    const bool negate = parse_negate(required(root, "negate", yaml_path), yaml_path);
    const YAML::Node occ_node = required(root, "occupied_thresh", yaml_path);
    const YAML::Node free_node = required(root, "free_thresh", yaml_path);
    const double occupied_thresh = scalar<double>(occ_node, "occupied_thresh", yaml_path, "a number");
    const double free_thresh = scalar<double>(free_node, "free_thresh", yaml_path, "a number");
    if (!(occupied_thresh >= 0.0 && occupied_thresh <= 1.0))
        throw InputError(yaml_path, occ_node.Mark().line + 1, "key 'occupied_thresh': must be in [0, 1]");
    if (!(free_thresh >= 0.0 && free_thresh <= occupied_thresh))
        throw InputError(yaml_path, free_node.Mark().line + 1, "key 'free_thresh': must be in [0, occupied_thresh]");
    std::string mode = "trinary";
    if (root["mode"].IsDefined()) {
        mode = scalar<std::string>(root["mode"], "mode", yaml_path, "trinary, scale or raw");
        if (mode != "trinary" && mode != "scale" && mode != "raw")
            throw InputError(yaml_path, root["mode"].Mark().line + 1, "key 'mode': expected trinary, scale or raw");
    }

    const GreyImage image = read_grey_image(resolve_relative(yaml_path, image_name));
    SourceGrid grid;
    grid.name = std::filesystem::path(yaml_path).stem().string();
    grid.geometry = GridGeometry{image.width, image.height, resolution, ox, oy};
    grid.cells.resize(static_cast<std::size_t>(grid.geometry.size()));
    for (int row = 0; row < image.height; ++row)
        for (int x = 0; x < image.width; ++x) {
            const int y = image.height - 1 - row;  // image row 0 is the largest y
            const int v = image.at(x, row);
            SourceCell c;
            if (mode == "raw") {
                // raw: the grey value is the occupancy in percent; above 100 is unknown.
                c = v > 100 ? SourceCell::Unknown
                            : (v / 100.0 > occupied_thresh ? SourceCell::Occupied
                                                           : (v / 100.0 < free_thresh ? SourceCell::Free : SourceCell::Unknown));
            } else {
                c = classify_grey(v, negate, occupied_thresh, free_thresh);
            }
            grid.cells[grid.geometry.index(x, y)] = c;
        }

    if (root["height_image"].IsDefined()) {
        const std::string height_name = scalar<std::string>(root["height_image"], "height_image", yaml_path, "a file name");
        const YAML::Node scale_node = required(root, "height_scale", yaml_path);
        const double scale = scalar<double>(scale_node, "height_scale", yaml_path, "a number");
        if (!(scale > 0.0) || !std::isfinite(scale))
            throw InputError(yaml_path, scale_node.Mark().line + 1, "key 'height_scale': must be a positive number");
        const std::string height_path = resolve_relative(yaml_path, height_name);
        const GreyImage heights = read_grey_image(height_path);
        if (heights.width != image.width || heights.height != image.height)
            throw InputError(height_path, 0, "height image size differs from the map image");
        grid.height_m.resize(grid.cells.size());
        for (int row = 0; row < image.height; ++row)
            for (int x = 0; x < image.width; ++x)
                grid.height_m[grid.geometry.index(x, image.height - 1 - row)] =
                    static_cast<float>(heights.at(x, row) * scale);
    }
    if (root["start"].IsDefined()) {
        // Our extension: where the vehicles start, in map coordinates.
        const YAML::Node s = root["start"];
        if (!s.IsSequence() || s.size() != 2)
            throw InputError(yaml_path, s.Mark().line + 1, "key 'start': expected [x, y]");
        const Vec2 p{scalar<double>(s[0], "start", yaml_path, "a number"), scalar<double>(s[1], "start", yaml_path, "a number")};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !grid.geometry.contains_point(p))
            throw InputError(yaml_path, s.Mark().line + 1, "key 'start': the point is not inside the map");
        grid.start = p;
    }
    if (root["airspace_free"].IsDefined())
        grid.airspace_free = scalar<bool>(root["airspace_free"], "airspace_free", yaml_path, "true or false");
    if (root["unknown"].IsDefined()) {
        // Our extension: what the map's unknown pixels are in the ground truth (--unknown overrides it).
        const YAML::Node u = root["unknown"];
        grid.unknown = parse_unknown_cells(scalar<std::string>(u, "unknown", yaml_path, "auto, free, occupied or outside"), yaml_path,
                                           u.Mark().line + 1);
    }
    return grid;
}

namespace {

constexpr double kHeightScale = 0.01;  // metres per grey level in written height images

std::string yaml_text(const std::string& stem, const GridGeometry& g, bool with_heights, bool airspace_free) {
    std::ostringstream y;
    y.precision(17);
    y << "image: " << stem << ".pgm\n"
      << "mode: trinary\n"
      << "resolution: " << g.resolution_m << "\n"
      << "origin: [" << g.origin_x_m << ", " << g.origin_y_m << ", 0.0]\n"
      << "negate: 0\n"
      << "occupied_thresh: 0.65\n"
      << "free_thresh: 0.196\n";
    if (with_heights) y << "height_image: " << stem << ".height.pgm\n" << "height_scale: " << kHeightScale << "\n";
    y << "airspace_free: " << (airspace_free ? "true" : "false") << "\n";
    return y.str();
}

}  // namespace

void save_ros_map(const World& world, const std::string& prefix) {
    const GridGeometry& g = world.geometry();
    GreyImage occupancy{g.width, g.height, std::vector<std::uint8_t>(static_cast<std::size_t>(g.size()))};
    GreyImage heights = occupancy;
    for (int row = 0; row < g.height; ++row)
        for (int x = 0; x < g.width; ++x) {
            const int i = g.index(x, g.height - 1 - row);
            const std::size_t k = static_cast<std::size_t>(row) * g.width + x;
            occupancy.pixels[k] = !world.explorable(i) ? 205 : (world.is_obstacle(i) ? 0 : 254);
            const long level = std::lround(world.height_m(i) / kHeightScale);
            if (level > 255) throw PreconditionError("save_ros_map: obstacle taller than 2.55 m cannot be stored");
            heights.pixels[k] = static_cast<std::uint8_t>(level);
        }
    const std::string stem = std::filesystem::path(prefix).filename().string();
    write_pgm(prefix + ".pgm", occupancy, "coexplore world " + world.name());
    write_pgm(prefix + ".height.pgm", heights, "coexplore obstacle heights, 0.01 m per grey level");
    write_file_atomically(prefix + ".yaml", yaml_text(stem, g, true, world.airspace_free()));
}

void save_ros_belief(const BeliefMap& belief, const std::string& prefix) {
    const GridGeometry& g = belief.geometry();
    GreyImage occupancy{g.width, g.height, std::vector<std::uint8_t>(static_cast<std::size_t>(g.size()))};
    for (int row = 0; row < g.height; ++row)
        for (int x = 0; x < g.width; ++x) {
            const CellState s = belief.state(g.index(x, g.height - 1 - row));
            occupancy.pixels[static_cast<std::size_t>(row) * g.width + x] =
                s == CellState::Free ? 254 : (s == CellState::Occupied ? 0 : 205);
        }
    const std::string stem = std::filesystem::path(prefix).filename().string();
    write_pgm(prefix + ".pgm", occupancy, "coexplore belief map");
    write_file_atomically(prefix + ".yaml", yaml_text(stem, g, false, false));
}

}  // namespace coex
