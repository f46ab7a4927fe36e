#include "coexplore/ugv/ugv_call_log.hpp"

#include <cstring>
#include <limits>

#include "coexplore/util/atomic_file.hpp"

namespace coex {

namespace {

constexpr char kMagic[8] = {'C', 'O', 'E', 'X', 'U', 'G', 'V', 'C'};
constexpr std::uint32_t kVersion = 1;

template <class T>
void put(std::string& out, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
}

void put_varint(std::string& out, std::uint64_t v) {
    while (v >= 0x80) {
        out.push_back(static_cast<char>((v & 0x7f) | 0x80));
        v >>= 7;
    }
    out.push_back(static_cast<char>(v));
}

// Writes the ascending cell list as a count and gaps.
void put_cells(std::string& out, const std::vector<int>& cells) {
    put_varint(out, cells.size());
    int last = -1;
    for (int i : cells) {
        put_varint(out, static_cast<std::uint64_t>(i - last));
        last = i;
    }
}

}  // namespace

UgvCallWriter::UgvCallWriter(const GridGeometry& g, const UgvCallParams& params)
    : g_(g), last_belief_(static_cast<std::size_t>(g.size()), CellState::Unknown), last_ignored_(static_cast<std::size_t>(g.size()), 0) {
    bytes_.append(kMagic, sizeof kMagic);
    put(bytes_, kVersion);
    put<std::int32_t>(bytes_, g.width);
    put<std::int32_t>(bytes_, g.height);
    for (double v : {g.resolution_m, g.origin_x_m, g.origin_y_m, params.planning_radius_m, params.max_speed_mps, params.max_accel_mps2,
                     params.allocation_fraction, params.max_piece_duration_s})
        put(bytes_, v);
}

void UgvCallWriter::add(double t_s, Vec2 p, Vec2 v, Vec2 a, const BeliefMap& belief, const std::vector<std::uint8_t>& ignored,
                        const std::vector<std::uint8_t>* claimed) {
    require(belief.geometry() == g_ && static_cast<int>(ignored.size()) == g_.size() &&
                (!claimed || static_cast<int>(claimed->size()) == g_.size()),
            "UgvCallWriter: the call's grid differs from the log's");
    for (double d : {t_s, p.x, p.y, v.x, v.y, a.x, a.y}) put(bytes_, d);
    const auto& states = belief.states();
    std::vector<int> changed;
    for (int i = 0; i < g_.size(); ++i)
        if (states[i] != last_belief_[i]) changed.push_back(i);
    put_varint(bytes_, changed.size());
    int last = -1;
    for (int i : changed) {
        put_varint(bytes_, static_cast<std::uint64_t>(i - last));
        bytes_.push_back(static_cast<char>(states[i]));
        last = i;
        last_belief_[i] = states[i];
    }
    changed.clear();
    for (int i = 0; i < g_.size(); ++i)
        if ((ignored[i] != 0) != (last_ignored_[i] != 0)) {
            changed.push_back(i);
            last_ignored_[i] = ignored[i] ? 1 : 0;
        }
    put_cells(bytes_, changed);
    bytes_.push_back(claimed ? 1 : 0);
    if (claimed) {
        changed.clear();
        for (int i = 0; i < g_.size(); ++i)
            if ((*claimed)[i] && !ignored[i]) changed.push_back(i);
        put_cells(bytes_, changed);
    }
    ++calls_;
}

void UgvCallWriter::save(const std::string& path) const { write_file_atomically(path, bytes_); }

UgvCallReader::UgvCallReader(const std::string& path) : path_(path), bytes_(read_file(path)) {
    auto fail = [&](const std::string& what) { throw InputError(path_ + ": " + what); };
    if (bytes_.size() < sizeof kMagic + 4 + 8 + 8 * 8 || std::memcmp(bytes_.data(), kMagic, sizeof kMagic) != 0)
        fail("not a UGV call log (expected the magic COEXUGVC and a header)");
    pos_ = sizeof kMagic;
    auto get = [&](auto& v) {
        std::memcpy(&v, bytes_.data() + pos_, sizeof v);
        pos_ += sizeof v;
    };
    std::uint32_t version = 0;
    get(version);
    if (version != kVersion) fail("UGV call log version " + std::to_string(version) + ", expected 1");
    std::int32_t w = 0, h = 0;
    get(w);
    get(h);
    g_.width = w;
    g_.height = h;
    for (double* d : {&g_.resolution_m, &g_.origin_x_m, &g_.origin_y_m, &params_.planning_radius_m, &params_.max_speed_mps,
                      &params_.max_accel_mps2, &params_.allocation_fraction, &params_.max_piece_duration_s})
        get(*d);
    if (w <= 0 || h <= 0 || static_cast<long long>(w) * h > 100'000'000LL || !(g_.resolution_m > 0))
        fail("UGV call log header: grid " + std::to_string(w) + " x " + std::to_string(h) + " is not valid");
    belief_ = BeliefMap(g_);
    ignored_.assign(static_cast<std::size_t>(g_.size()), 0);
}

bool UgvCallReader::next(UgvCall& call) {
    if (pos_ == bytes_.size()) return false;
    const std::size_t record_at = pos_;
    auto fail = [&](const std::string& what) { throw InputError(path_ + ": call record at byte " + std::to_string(record_at) + ": " + what); };
    auto byte = [&]() -> std::uint8_t {
        if (pos_ >= bytes_.size()) fail("truncated");
        return static_cast<std::uint8_t>(bytes_[pos_++]);
    };
    auto varint = [&]() {
        std::uint64_t v = 0;
        for (int shift = 0;; shift += 7) {
            if (shift > 35) fail("varint too long");
            const std::uint8_t b = byte();
            v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
            if (!(b & 0x80)) break;
        }
        return v;
    };
    auto cells = [&](auto&& on_cell, bool with_state) {
        const std::uint64_t n = varint();
        if (n > static_cast<std::uint64_t>(g_.size())) fail("more cells than the grid has");
        long long last = -1;
        for (std::uint64_t k = 0; k < n; ++k) {
            last += static_cast<long long>(varint());
            if (last >= g_.size()) fail("cell index beyond the grid");
            on_cell(static_cast<int>(last), with_state ? byte() : std::uint8_t{0});
        }
    };
    double d[7];
    if (bytes_.size() - pos_ < sizeof d) fail("truncated");
    std::memcpy(d, bytes_.data() + pos_, sizeof d);
    pos_ += sizeof d;
    call.t_s = d[0];
    call.p = {d[1], d[2]};
    call.v = {d[3], d[4]};
    call.a = {d[5], d[6]};
    cells(
        [&](int i, std::uint8_t s) {
            if (s > static_cast<std::uint8_t>(CellState::Outside)) fail("cell state " + std::to_string(s) + " is not 0-3");
            belief_.set(i, static_cast<CellState>(s));
        },
        true);
    cells([&](int i, std::uint8_t) { ignored_[i] ^= 1; }, false);
    const std::uint8_t has_claim = byte();
    if (has_claim > 1) fail("claim flag must be 0 or 1");
    call.claimed.reset();
    if (has_claim) {
        std::vector<std::uint8_t> claimed = ignored_;
        cells([&](int i, std::uint8_t) { claimed[i] = 1; }, false);
        call.claimed = std::move(claimed);
    }
    call.belief = belief_;
    call.ignored = ignored_;
    return true;
}

}  // namespace coex
