#pragma once
// The integrators of the executive (report section 3.3 (4): "The INTEGn subroutine performs unity
// gain integration, and INTEGC performs 1/10 gain integration"), in NEWFI form. Each frame
//   INTEGG:  ZG(i) = ZG(i) + DZG(i),       i = 1..14
//   INTEGN:  ZN(i) = ZN(i) + DZN(i),       i = 1..12
//   INTEGC:  ZC(i) = ZC(i) + DZC(i)/10,    i = 1..18 (the divide truncates, as DIVAL does)
// and each sum is limited to +-Y(i) by LIMIT, except where Y(i) is zero: no limit (reconstruction,
// docs/routines.md). The loops run from the last element down, as the listings' BJP loops do.

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

namespace detail {

// Z(i) = the sum, limited by Y(i) unless Y(i) is zero (ENTAUB'Y, JPAUZ over the RJP'LIMIT).
template <class ZArray, class YArray, class Sum>
void store_limited(const ZArray& z, const YArray& y, int i, const Sum& sum) {
  using namespace fixed::literals;
  const auto limit = y(i).read();
  z(i) = limit == 0_c ? sum : limited(sum, limit);
}

}  // namespace detail

inline constexpr fixed::Routine kIntegg{"INTEGG"};
inline constexpr fixed::Routine kIntegn{"INTEGN"};
inline constexpr fixed::Routine kIntegc{"INTEGC"};

namespace detail {

template <fixed::policy P, class Z, class DZ, class Y>
void integrate_unity(fixed::CellBlock stl, const Z& z_cells, const DZ& dz_cells, const Y& y_cells) {
  const auto z = fixed::bind_array<P>(z_cells, stl);
  const auto dz = fixed::bind_array<P>(dz_cells, stl);
  const auto y = fixed::bind_array<P>(y_cells, stl);
  for (int i = static_cast<int>(z.size()); i >= 1; --i) store_limited(z, y, i, z(i) + dz(i));
}

}  // namespace detail

template <fixed::policy P>
void integg(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kIntegg};
  detail::integrate_unity<P>(stl, sharp::stl::IZG, sharp::stl::IDZG, sharp::stl::IYG);
}

template <fixed::policy P>
void integn(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kIntegn};
  detail::integrate_unity<P>(stl, sharp::stl::IZN, sharp::stl::IDZN, sharp::stl::IYN);
}

// The 1/10 gain: DZC(i) sign-extended into A (ENTAU, RSHA 18), divided by 10; the quotient's counts
// are ZC's (a gain, not a change of scale: the relabel).
template <fixed::policy P>
void integc(fixed::CellBlock stl) {
  using namespace fixed::literals;
  using Z = typename sharp::stl::quantity_t<sharp::stl::IZC>;
  const fixed::RoutineScope<P> routine{kIntegc};
  const auto ZC = fixed::bind_array<P>(sharp::stl::IZC, stl);
  const auto DZC = fixed::bind_array<P>(sharp::stl::IDZC, stl);
  const auto YC = fixed::bind_array<P>(sharp::stl::IYC, stl);
  for (int i = static_cast<int>(ZC.size()); i >= 1; --i) {
    const auto tenth = fixed::relabel<typename Z::scale, typename Z::unit>(fixed::widen(DZC(i)) / 10_c);
    detail::store_limited(ZC, YC, i, tenth + ZC(i));
  }
}

SHARP_NEWFI_EXTERN(integg);
SHARP_NEWFI_EXTERN(integn);
SHARP_NEWFI_EXTERN(integc);

}  // namespace sharp::avionics_fixed
