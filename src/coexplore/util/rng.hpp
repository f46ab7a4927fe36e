#pragma once
// Seeded pseudo-random generator with a fixed, platform-independent output sequence
// (splitmix64 state update; the standard library's distributions are implementation-defined,
// so the conversions to ranges are done here).
#include <cstdint>

namespace coex {

class Rng {
public:
    /// The state starts at a hash of the seed. It must not start at an affine function of it:
    /// the state advances by a constant, so seed s + k would then replay seed s's stream k draws
    /// later (the random world of seed 6 was the world of seed 1 without its first obstacle).
    explicit Rng(std::uint64_t seed) : state_(mix(seed + 0x632BE59BD9B4E019ULL)) {}

    std::uint64_t next_u64() { return mix(state_ += kGolden); }
    /// Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next_u64() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Uniform integer in [lo, hi] (inclusive).
    int uniform_int(int lo, int hi) {
        const auto span = static_cast<std::uint64_t>(hi - lo + 1);
        return lo + static_cast<int>(next_u64() % span);
    }

private:
    static constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
    // splitmix64's output function (Steele, Lea, Flood 2014).
    static std::uint64_t mix(std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    std::uint64_t state_;
};

}  // namespace coex
