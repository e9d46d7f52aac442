#pragma once
// The AVX half of core/flight.h: compiled with -mavx in its own file, called only on CPUs
// that have AVX. Four aircraft at a time, with the scalar code's bits (no FMA: AVX has
// none); each returns how many aircraft it did, a multiple of 4.
#include <cstddef>
#include <cstdint>

#include "flight.h"

namespace sidestep::avx {

// turn_block for the first 4 floor(n / 4) aircraft. An aircraft whose angle falls outside
// wrap()'s fast range (a turn either way of [-pi, pi), or NaN) keeps its heading and is
// listed in redo[0, redo_count): the caller turns it with the scalar code. redo holds n.
std::size_t turn(const Flight& f, const double* safe, const double* noise,
                 const std::uint8_t* arrived, double* heading, std::size_t n, std::uint32_t* redo,
                 std::size_t& redo_count);

// fly_block for the first 4 floor(n / 4) aircraft.
std::size_t fly(const Flight& f, const FlyArrays& a, double arrival_at, std::size_t n);

}  // namespace sidestep::avx
