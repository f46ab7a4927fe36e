#pragma once
// MovingAI grid benchmark format (Sturtevant 2012): "type", "height H", "width W", "map", then
// H rows of W characters; '.', 'G', 'S' passable, '@', 'O', 'T', 'W' obstacles. LF or CRLF.
#include <string>

#include "coexplore/map/source_grid.hpp"

namespace coex {

/// resolution_m: the metric size of one character (the format has none).
SourceGrid load_movingai_map(const std::string& path, double resolution_m);

}  // namespace coex
