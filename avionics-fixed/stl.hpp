#pragma once
// The STOLAND avionics common block as the NEWFI routines see it: COMMON /STL/ IA(1400) of Fig. 2.3,
// one 18-bit word per cell, cells numbered from 1 as in the FORTRAN and Appendix B-3.
#include <array>
#include <cstddef>

#include "word/word.hpp"

namespace sharp::avionics_fixed {

inline constexpr std::size_t kStlCells = 1400;
using StlCommon = std::array<word::Word, kStlCells>;

}  // namespace sharp::avionics_fixed
