#pragma once
// Wall-clock milliseconds for the planning times of the logs (timing fields only: no decision
// depends on them).
#include <chrono>

namespace coex {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace coex
