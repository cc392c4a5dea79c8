/// @file
/// @brief The largest time limit and seed, and the seed handed to OMPL: one
/// place, so that the command line and the problem files agree.
#pragma once

#include <cstdint>
#include <limits>

namespace qmp::problem {

/// The largest time limit accepted, in seconds (about 116 days), on the
/// command line and in problem files; a larger one is an input error.
/// OMPL turns a time limit into a std::chrono time point in nanoseconds,
/// which overflows past about 9.2e9 s, and the run then times out at once.
constexpr double kMaxTimeLimit = 1e7;

/// Seeds are whole numbers from 0 to kMaxSeed (OMPL's generators are
/// 32-bit Mersenne twisters).
constexpr std::uint64_t kMaxSeed = 0xFFFFFFFFu;

/// The value passed to ompl::RNG::setSeed and QMP's setSeed for the seed a
/// user gave. OMPL refuses 0 (setSeed(0) warns and keeps a time-based
/// seed), so 0 is passed as 2^32, which OMPL's 32-bit Mersenne twister
/// reduces to 0: seed 0 is a run of its own, the same from the command line
/// and from a file, and every other seed is passed unchanged.
inline std::uint_fast32_t omplSeed(std::uint64_t seed) {
  constexpr bool wide = std::numeric_limits<std::uint_fast32_t>::max() > kMaxSeed;
  if (seed != 0) return static_cast<std::uint_fast32_t>(seed);
  if constexpr (wide) {
    return static_cast<std::uint_fast32_t>(kMaxSeed + 1);
  } else {
    return static_cast<std::uint_fast32_t>(kMaxSeed);
  }
}

}  // namespace qmp::problem
