#pragma once
// The STOLAND avionics common block, COMMON /STL/ IA(1400) of Fig. 2.3 extended to IA(1600) for the
// autopilot's cells (docs/stl.md): one 18-bit word per cell, cells numbered from 1 as in the FORTRAN
// and Appendix B-3. Its one definition is the X-macro tables stl_cells.def (Appendix B),
// stl_routine_cells.def and the stl_<area>_cells.def of the autopilot areas (cells the routines add); from
// them come the typed NEWFI cells below, the runtime table (`table()`, `sharp stl`) and the 1819A
// include the listings assemble with (docs/stl.md).
#include <array>
#include <cstddef>
#include <ratio>
#include <string>
#include <type_traits>

#include "common/common_block.hpp"
#include "fixed/fixed.hpp"
#include "word/word.hpp"

namespace sharp::stl {

inline constexpr std::size_t kCells = 1600;
using StlCommon = std::array<word::Word, kCells>;

// The quantity a cell, array or alias descriptor holds: quantity_t<IPHCOM> is deg x 360.
template <const auto& Descriptor>
using quantity_t = typename std::remove_cvref_t<decltype(Descriptor)>::quantity;

namespace detail {
// The cell an alias names: the scalar itself (index 0) or the array's element, checked at compile time.
template <class Q>
consteval int aliased(const fixed::Cell<Q>& target, int index) {
  if (index != 0) throw "an alias of a scalar has index 0";
  return target.number;
}
template <class Q, std::size_t N>
consteval int aliased(const fixed::CellArray<Q, N>& target, int index) {
  if (index < 1 || index > static_cast<int>(N)) throw "an alias of an array element has an index in 1..N";
  return target.first() + index - 1;
}
}  // namespace detail

#define STL_QUANTITY(NUM, DEN, UNIT) fixed::Scaled<typename std::ratio<NUM, DEN>::type, fixed::unit::UNIT>
#define STL_CELL(NAME, LABEL, CELL, NUM, DEN, UNIT, ADDRESS, DESCRIPTION, EVIDENCE) \
  inline constexpr fixed::Cell<STL_QUANTITY(NUM, DEN, UNIT)> NAME{#NAME, CELL};
#define STL_ARRAY(NAME, LABEL, FIRST, COUNT, NUM, DEN, UNIT, ADDRESS, DESCRIPTION, EVIDENCE) \
  static_assert(COUNT > 1, #NAME ": an array has at least two elements; a single cell is an STL_CELL"); \
  inline constexpr fixed::CellArray<STL_QUANTITY(NUM, DEN, UNIT), COUNT> NAME{#NAME, FIRST};
#define STL_ALIAS(NAME, LABEL, TARGET, INDEX, ADDRESS, EVIDENCE) \
  inline constexpr fixed::Cell<quantity_t<TARGET>> NAME{#NAME, detail::aliased(TARGET, INDEX)};
#include "avionics-fixed/stl_cells.def"
#include "avionics-fixed/stl_routine_cells.def"
#include "avionics-fixed/stl_modes_cells.def"
#include "avionics-fixed/stl_vertical_cells.def"
#include "avionics-fixed/stl_lateral_cells.def"
#include "avionics-fixed/stl_speed_cells.def"
#include "avionics-fixed/stl_navigation_cells.def"
#include "avionics-fixed/stl_ils_cells.def"  // nav-ils: the ILS cells
#include "avionics-fixed/stl_navfilter_cells.def"
#include "avionics-fixed/stl_wind_cells.def"  // nav-wind: AIRACC, WIND, ILSWND (issue 7)
#include "avionics-fixed/stl_vor_cells.def"  // vor: VORDME, VORTAC, VORTRY (issue 7)
#include "avionics-fixed/stl_navcom_cells.def"  // navrest: AUTONV, FRMTO, MODOFF, NAVOFF (issue 7)
#include "avionics-fixed/stl_guidance_cells.def"  // traj: the reference trajectory (issue 8)
#include "avionics-fixed/stl_g4dbeg_cells.def"  // g4dbeg: the 4D guidance (issue 8)
#include "avionics-fixed/stl_approach_cells.def"  // approach: glide slope and flare (issue 8)
#include "avionics-fixed/stl_locapp_cells.def"  // locapp: the lateral MLS approach (issue 8)
#include "avionics-fixed/stl_ap4d_cells.def"  // ap4d: the 4D autopilot (issue 8)
#include "avionics-fixed/stl_user_cells.def"
#undef STL_ALIAS
#undef STL_ARRAY
#undef STL_CELL
#undef STL_QUANTITY

// Every cell, array and alias of the .def tables with its 1819A address, built once.
const common::CommonBlock& table();
// The 1819A include of the block (what `sharp stl --include` writes), for assembling in memory.
std::string assembler_include();

}  // namespace sharp::stl
