#pragma once
// A record of the UGV's planning calls in a run: at every call the belief, the UGV's state and
// the frontier cells it is told to leave out, so that a benchmark (bench/ugv_calls.cpp) can
// replay the exact sequence of calls on a fresh planner, warm starts included.
//
// File format (binary, little-endian, version 1): the magic "COEXUGVC", a uint32 version, the
// grid geometry (int32 width, height; float64 resolution, origin x, origin y), the planner and
// trajectory parameters (float64 planning radius, max speed, max acceleration, allocation
// fraction, max piece duration), then one record per call: float64 t, x, y, vx, vy, ax, ay; the
// cells whose belief state changed since the previous call (varint count, then per cell the
// varint gap to the previous index and one state byte); the cells whose given-up flag flipped
// (varint count, varint gaps); a byte 1 when the call had a UAV claim, followed by the claimed
// cells beyond the given-up ones (varint count, varint gaps). Gaps are from -1 for the first
// cell. The end of the file ends the records.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coexplore/map/belief_map.hpp"

namespace coex {

struct UgvCallParams {
    double planning_radius_m = 0.45;
    double max_speed_mps = 1.0;
    double max_accel_mps2 = 1.0;
    double allocation_fraction = 0.9;
    double max_piece_duration_s = 1.0;
};

struct UgvCall {
    double t_s = 0;
    Vec2 p{}, v{}, a{};
    BeliefMap belief;
    std::vector<std::uint8_t> ignored;                 ///< frontier cells given up on
    std::optional<std::vector<std::uint8_t>> claimed;  ///< ignored plus the UAV's claim, when there was one
};

class UgvCallWriter {
public:
    UgvCallWriter(const GridGeometry& g, const UgvCallParams& params);
    void add(double t_s, Vec2 p, Vec2 v, Vec2 a, const BeliefMap& belief, const std::vector<std::uint8_t>& ignored,
             const std::vector<std::uint8_t>* claimed);
    int calls() const { return calls_; }
    /// Writes the file atomically (InputError naming it on failure).
    void save(const std::string& path) const;

private:
    GridGeometry g_;
    std::string bytes_;
    std::vector<CellState> last_belief_;
    std::vector<std::uint8_t> last_ignored_;
    int calls_ = 0;
};

class UgvCallReader {
public:
    /// Reads the whole file; InputError naming it when it is not a valid call log.
    explicit UgvCallReader(const std::string& path);
    const GridGeometry& geometry() const { return g_; }
    const UgvCallParams& params() const { return params_; }
    /// The next call (belief and flags accumulated over the records so far); false at the end.
    bool next(UgvCall& call);

private:
    std::string path_, bytes_;
    std::size_t pos_ = 0;
    GridGeometry g_;
    UgvCallParams params_;
    BeliefMap belief_;
    std::vector<std::uint8_t> ignored_;
};

}  // namespace coex
