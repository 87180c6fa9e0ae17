#pragma once
// The navigation filters DIRCOS, INERAC, COMFIL and INERGM in NEWFI form (Table 3.2's names;
// reconstruction after gnc-notes C1 and C4, docs/navigation.md "The navigation filters").
//
// DIRCOS: SINCOS of IPHI, ITHETA, IPSI (the Euler angles from the runway axes, within +-180 deg) and
// the 3-2-1 direction cosines body -> runway at 2**15, by rows (x forward, y right, z down):
//   C11 = ct cp   C12 = (sf st) cp - cf sp   C13 = (cf st) cp + sf sp
//   C21 = ct sp   C22 = (sf st) sp + cf cp   C23 = (cf st) sp - sf cp
//   C31 = -st     C32 = sf ct                C33 = cf ct          (each product shifted 15)
//
// INERAC: the specific force at 1000 per g (IACCZB's 250 per g times 4), resolved per runway axis in
// the accumulator (sum of Cij fj, shifted 15), to 1024 per ft/s**2 (x 33737, shifted 10: 32.174 x
// 1.024 x 2**10), gravity removed: AXNAV, AYNAV as they are, AZNAV (up) = -(the z sum) - 32946.
//
// COMFIL, one third-order complementary filter per axis (gnc-notes C4), e the residual at 4 per ft:
//   X residue R (1024 per ft):  R += V x 0.8 + (K1 e >> 12);   X += R / D (truncated), R -= that x D
//   V residue VR (4096 per ft/s): VR += A x 0.2 + B x 0.0125 + (K2 e >> 10); V += VR / 64, VR -= that x 64
//   B (16384 per ft/s**2):      B += K3 e >> 12
// with D = 4096 for x and y (4 ft counts), 256 for h (1/4 ft counts). The residual is
//   e = 16 LIMIT(Z - X, 4095) - R/256 (x, y),   e = (Z - X) - R/256 (h),
// faded in after a gated switch (e x NAVSW / NAVFD while NAVSW < NAVFD) and limited to 2047 counts.
// The horizontal fix is INAVSL's (MLS 2, TACAN 1, ILS 3, VOR/DME 4 on TACAN's gains); the height's
// IHSRC: radar (2) when valid below RADLM, the MLS or ILS elevation height (3) with MLS and DS14 or
// with ILS, else baro (1) IZCG - IRNALT.
// Dead reckoning (INAVSL 0): V = VAIR + WND, VR = 0, B bled by B/32 per frame, e = 0, X integrated.
// At a switch of either source NAVSW restarts at 0 (else it counts to 32767) and a first residual beyond
// the gate (NAVGH any horizontal axis, NAVGV vertical) sets the fade. The first frame (NAVIN clear)
// takes the initial condition: X Y H = XCG YCG HCG, V = VGND x (C11, C21), HDTCM; residues and biases 0.
//
// INERGM: the ground speed VGNAV = SQRT(XDNAV**2 + YDNAV**2) at 100 per ft/s (x 25, shifted 4) and the
// inertial flight-path angle GAMNV = atan(HDNAV / VG) at 360 per deg: t = HDNAV 2**15 / VG (limited to
// +-0.5), atan t = t (1 - t**2/3 + t**4/5), x 20626 shifted 15; 0 below 16 ft/s of ground speed.

#include <ratio>

#include "avionics-fixed/conventions.hpp"
#include "avionics-fixed/limit.hpp"
#include "avionics-fixed/navigation.hpp"
#include "avionics-fixed/stl.hpp"
#include "fixed/fixed.hpp"

namespace sharp::avionics_fixed {

inline constexpr fixed::Routine kDircos{"DIRCOS"};
inline constexpr fixed::Routine kInerac{"INERAC"};
inline constexpr fixed::Routine kComfil{"COMFIL"};
inline constexpr fixed::Routine kInergm{"INERGM"};

// IHSRC's codes.
inline constexpr int kHeightBaro = 1;
inline constexpr int kHeightRadar = 2;
inline constexpr int kHeightElevation = 3;

// The first of each source's three gains in IKNAV.
inline constexpr int kGainsMls = 1;
inline constexpr int kGainsTacan = 4;
inline constexpr int kGainsIls = 7;
inline constexpr int kGainsElevation = 10;
inline constexpr int kGainsBaro = 13;
inline constexpr int kGainsRadar = 16;

// The residual's limit (512 ft at 4 per ft) and the horizontal difference's before the shift by 16.
inline constexpr int kResidualLimit = 2047;
inline constexpr int kDifferenceLimit = 4095;
inline constexpr int kSwitchClockMax = 32767;

namespace detail {

// The same word read as another cell's quantity (a relabel, no machine operation).
template <class To, class X>
constexpr To as(const X& x) {
  return fixed::relabel<typename To::scale, typename To::unit>(x);
}

// (A x B) >> K into a word read as To: MULAL, RSHA K.
template <int K, class To, class A, class B>
To product(const A& a, const B& b) {
  return as<To>(fixed::narrow(fixed::shift_right<K>(a * b)));
}

template <fixed::policy P>
using Counts = fixed::Scaled<std::ratio<1>, fixed::unit::counts, P>;

// A small code (a source's) as a word.
template <fixed::policy P>
Counts<P> code(int n) {
  return Counts<P>::from_word(*word::Word::from_int(n));
}

// The residue step: S = residue + increment, Q = S / D (truncated), residue = S - Q D, coarse += Q.
template <fixed::policy P, int D, class Coarse, class Residue>
void carry_residue(Coarse& coarse, Residue& residue, const Counts<P>& increment) {
  using C = Counts<P>;
  const C sum = as<C>(residue.read()) + increment;
  const C q = as<C>(fixed::widen(sum) / fixed::Constant<D>{});
  residue = as<fixed::value_t<Residue>>(sum - as<C>(fixed::narrow(q * fixed::Constant<D>{})));
  coarse = coarse.read() + as<fixed::value_t<Coarse>>(q);
}

}  // namespace detail

template <fixed::policy P>
void dircos(fixed::CellBlock stl) {
  namespace cell = sharp::stl;
  using detail::product;
  using R = detail::Ratio15<P>;
  const fixed::RoutineScope<P> routine{kDircos};
  const auto [sf, cf] = detail::sincos<P>(fixed::bind<P>(cell::IPHI, stl).read());
  const auto [st, ct] = detail::sincos<P>(fixed::bind<P>(cell::ITHETA, stl).read());
  const auto [sp, cp] = detail::sincos<P>(fixed::bind<P>(cell::IPSI, stl).read());
  const R sfst = product<15, R>(sf, st);
  const R cfst = product<15, R>(cf, st);
  const auto c = fixed::bind_array<P>(cell::IDCBR, stl);
  c(1) = product<15, R>(ct, cp);
  c(2) = product<15, R>(sfst, cp) - product<15, R>(cf, sp);
  c(3) = product<15, R>(cfst, cp) + product<15, R>(sf, sp);
  c(4) = product<15, R>(ct, sp);
  c(5) = product<15, R>(sfst, sp) + product<15, R>(cf, cp);
  c(6) = product<15, R>(cfst, sp) - product<15, R>(sf, cp);
  c(7) = -st;
  c(8) = product<15, R>(sf, ct);
  c(9) = product<15, R>(cf, ct);
}

template <fixed::policy P>
void inerac(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using detail::as;
  using C = detail::Counts<P>;
  const fixed::RoutineScope<P> routine{kInerac};
  const auto c = fixed::bind_array<P>(cell::IDCBR, stl);
  const C fx = as<C>(fixed::bind<P>(cell::IACCXB, stl).read());
  const C fy = as<C>(fixed::bind<P>(cell::IACCYB, stl).read());
  const C fz = as<C>(fixed::shift_left<2>(fixed::bind<P>(cell::IACCZB, stl).read()));  // 1000 per g
  // Row i of C times f in the accumulator, to 1000 per g, then to 1024 per ft/s**2.
  const auto axis = [&](int i) {
    const auto sum = as<C>(c(i)) * fx + as<C>(c(i + 1)) * fy + as<C>(c(i + 2)) * fz;
    const C g1000 = as<C>(fixed::narrow(fixed::shift_right<15>(sum)));
    return detail::product<10, C>(g1000, 33737_c);
  };
  using A = fixed::value_t<decltype(fixed::bind<P>(cell::IAXNAV, stl))>;
  fixed::bind<P>(cell::IAXNAV, stl) = as<A>(axis(1));
  fixed::bind<P>(cell::IAYNAV, stl) = as<A>(axis(4));
  fixed::bind<P>(cell::IAZNAV, stl) = as<A>(-axis(7) - C::template from_counts<32946>());
}

namespace detail {

// One axis of COMFIL's update with its residual e (already faded and limited) and gains K1..K3.
template <fixed::policy P, int D, class X, class V, class A>
void filter_axis(fixed::CellBlock stl, int axis, X& position, V& velocity, const A& acceleration,
                 const Counts<P>& e, int gains) {
  namespace cell = sharp::stl;
  using namespace fixed::literals;
  using C = Counts<P>;
  const auto k = fixed::bind_array<P>(cell::IKNAV, stl);
  auto residue = fixed::bind_array<P>(cell::INAVR, stl)(axis);
  auto velocity_residue = fixed::bind_array<P>(cell::IDNVR, stl)(axis);
  auto bias = fixed::bind_array<P>(cell::IBNAV, stl)(axis);
  const C b = as<C>(bias.read());
  const C dx = product<15, C>(as<C>(velocity.read()), 26214_c) + product<12, C>(as<C>(k(gains).read()), e);
  carry_residue<P, D>(position, residue, dx);
  const C dv = product<15, C>(as<C>(acceleration.read()), 6554_c) + product<15, C>(b, 410_c) +
               product<10, C>(as<C>(k(gains + 1).read()), e);
  carry_residue<P, 64>(velocity, velocity_residue, dv);
  bias = as<fixed::value_t<decltype(bias)>>(b + product<12, C>(as<C>(k(gains + 2).read()), e));
}

// Dead reckoning on one horizontal axis: V = VAIR + WND, the position integrated, the bias bled.
template <fixed::policy P, class X, class V, class Air, class Wind>
void reckon_axis(fixed::CellBlock stl, int axis, X& position, V& velocity, const Air& air, const Wind& wind) {
  namespace cell = sharp::stl;
  using namespace fixed::literals;
  using C = Counts<P>;
  velocity = air.read() + wind.read();
  auto residue = fixed::bind_array<P>(cell::INAVR, stl)(axis);
  fixed::bind_array<P>(cell::IDNVR, stl)(axis) = 0_c;
  fixed::bind_array<P>(cell::INERR, stl)(axis) = 0_c;
  auto bias = fixed::bind_array<P>(cell::IBNAV, stl)(axis);
  const C b = as<C>(bias.read());
  bias = as<fixed::value_t<decltype(bias)>>(b - product<15, C>(b, 1024_c));
  carry_residue<P, 4096>(position, residue, product<15, C>(as<C>(velocity.read()), 26214_c));
}

// e = 16 LIMIT(Z - X, 4095) - R/256: the horizontal residual at 4 per ft.
template <fixed::policy P, class Z, class X>
Counts<P> horizontal_residual(fixed::CellBlock stl, int axis, const Z& fix, const X& position) {
  namespace cell = sharp::stl;
  using C = Counts<P>;
  const C d = limited(as<C>(fix - position), C::template from_counts<kDifferenceLimit>());
  const C r = as<C>(fixed::shift_right<8>(fixed::bind_array<P>(cell::INAVR, stl)(axis).read()));
  return as<C>(fixed::shift_left<4>(d)) - r;
}

// |e| beyond the gate.
template <fixed::policy P>
bool beyond(const Counts<P>& e, const Counts<P>& gate) {
  return gate < abs(e);
}

// e x NAVSW / NAVFD while the fade runs; the fade flag cleared when it has run out.
template <fixed::policy P, class Flag>
Counts<P> faded(fixed::CellBlock stl, Flag& flag, const Counts<P>& e) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using C = Counts<P>;
  if (flag.read() == 0_c) return e;
  const C clock = as<C>(fixed::bind<P>(cell::INAVSW, stl).read());
  const C frames = as<C>(fixed::bind<P>(cell::INAVFD, stl).read());
  if (!(clock < frames)) {
    flag = 0_c;
    return e;
  }
  return as<C>((e * clock) / frames);
}

template <fixed::policy P>
Counts<P> limited_residual(const Counts<P>& e) {
  return limited(e, Counts<P>::template from_counts<kResidualLimit>());
}

template <fixed::policy P>
void initialise(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using C = Counts<P>;
  fixed::bind<P>(cell::IXNAV, stl) = fixed::bind<P>(cell::IXCG, stl).read();
  fixed::bind<P>(cell::IYNAV, stl) = fixed::bind<P>(cell::IYCG, stl).read();
  fixed::bind<P>(cell::IHNAV, stl) = fixed::bind<P>(cell::IHCG, stl).read();
  const auto c = fixed::bind_array<P>(cell::IDCBR, stl);
  const C vg = as<C>(fixed::bind<P>(cell::IVGND, stl).read());
  // 100 to 64 per ft/s: x 20972, shifted 15.
  const auto to64 = [](const C& v100) { return product<15, C>(v100, 20972_c); };
  using Speed = fixed::value_t<decltype(fixed::bind<P>(cell::IXDNAV, stl))>;
  fixed::bind<P>(cell::IXDNAV, stl) = as<Speed>(to64(product<15, C>(vg, as<C>(c(1).read()))));
  fixed::bind<P>(cell::IYDNAV, stl) = as<Speed>(to64(product<15, C>(vg, as<C>(c(4).read()))));
  fixed::bind<P>(cell::IHDNAV, stl) = as<Speed>(to64(as<C>(fixed::bind<P>(cell::IHDTCM, stl).read())));
  for (int i = 1; i <= 3; ++i) {
    fixed::bind_array<P>(cell::INAVR, stl)(i) = 0_c;
    fixed::bind_array<P>(cell::IDNVR, stl)(i) = 0_c;
    fixed::bind_array<P>(cell::IBNAV, stl)(i) = 0_c;
    fixed::bind_array<P>(cell::INERR, stl)(i) = 0_c;
  }
  fixed::bind<P>(cell::INAVLS, stl) = fixed::bind<P>(cell::INAVSL, stl).read();
  fixed::bind<P>(cell::IHSRC, stl) = 0_c;
  fixed::bind<P>(cell::INAVSW, stl) = 0_c;
  fixed::bind<P>(cell::INAVFH, stl) = 0_c;
  fixed::bind<P>(cell::INAVFV, stl) = 0_c;
  auto INAVIN = fixed::bind<P>(cell::INAVIN, stl);
  INAVIN = set_discrete<fixed::value_t<decltype(INAVIN)>>();
}

// IHSRC's source this frame, and the height fix it gives (4 per ft).
template <fixed::policy P>
std::pair<int, Counts<P>> height_fix(fixed::CellBlock stl, int navaid) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using C = Counts<P>;
  const C radar = as<C>(fixed::bind<P>(cell::IRDALT, stl).read());
  if (!(fixed::bind<P>(cell::IRDVAL, stl) == 0_c) && radar < as<C>(fixed::bind<P>(cell::IRADLM, stl).read()))
    return {kHeightRadar, radar};
  if (navaid == kMls && !(fixed::bind<P>(cell::IDS14, stl) == 0_c))
    return {kHeightElevation, as<C>(fixed::bind<P>(cell::IHMLS, stl).read())};
  if (navaid == kIls) return {kHeightElevation, as<C>(fixed::bind<P>(cell::IHILS, stl).read())};
  return {kHeightBaro, as<C>(fixed::bind<P>(cell::IZCG, stl) - fixed::bind<P>(cell::IRNALT, stl))};
}

}  // namespace detail

template <fixed::policy P>
void comfil(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using detail::as;
  using C = detail::Counts<P>;
  const fixed::RoutineScope<P> routine{kComfil};
  if (fixed::bind<P>(cell::INAVIN, stl) == 0_c) {
    detail::initialise<P>(stl);
    return;
  }
  const int navaid = as<C>(fixed::bind<P>(cell::INAVSL, stl).read()).counts();
  const auto [source, height] = detail::height_fix<P>(stl, navaid);
  auto INAVLS = fixed::bind<P>(cell::INAVLS, stl);
  auto IHSRC = fixed::bind<P>(cell::IHSRC, stl);
  auto INAVSW = fixed::bind<P>(cell::INAVSW, stl);
  using Code = fixed::value_t<decltype(IHSRC)>;
  const bool horizontal_switch = !(INAVLS.read() == fixed::bind<P>(cell::INAVSL, stl).read());
  const bool vertical_switch = !(as<C>(IHSRC.read()) == detail::code<P>(source));
  if (horizontal_switch || vertical_switch)
    INAVSW = 0_c;
  else if (INAVSW.read() < as<fixed::value_t<decltype(INAVSW)>>(C::template from_counts<kSwitchClockMax>()))
    INAVSW = INAVSW.read() + fixed::value_t<decltype(INAVSW)>::template from_counts<1>();
  INAVLS = fixed::bind<P>(cell::INAVSL, stl).read();
  IHSRC = as<Code>(detail::code<P>(source));
  const auto e = fixed::bind_array<P>(cell::INERR, stl);
  auto IXNAV = fixed::bind<P>(cell::IXNAV, stl);
  auto IYNAV = fixed::bind<P>(cell::IYNAV, stl);
  auto IHNAV = fixed::bind<P>(cell::IHNAV, stl);
  auto IXDNAV = fixed::bind<P>(cell::IXDNAV, stl);
  auto IYDNAV = fixed::bind<P>(cell::IYDNAV, stl);
  auto IHDNAV = fixed::bind<P>(cell::IHDNAV, stl);
  // The height channel: always a source.
  auto INAVFV = fixed::bind<P>(cell::INAVFV, stl);
  C eh = height - as<C>(IHNAV.read()) - as<C>(fixed::shift_right<8>(fixed::bind_array<P>(cell::INAVR, stl)(3).read()));
  if (vertical_switch) {
    if (detail::beyond<P>(eh, as<C>(fixed::bind<P>(cell::INAVGV, stl).read())))
      INAVFV = set_discrete<fixed::value_t<decltype(INAVFV)>>();
    else
      INAVFV = 0_c;
  }
  eh = detail::limited_residual<P>(detail::faded<P>(stl, INAVFV, eh));
  e(3) = as<fixed::value_t<decltype(e(3))>>(eh);
  const int vertical_gains =
      source == kHeightRadar ? kGainsRadar : (source == kHeightElevation ? kGainsElevation : kGainsBaro);
  detail::filter_axis<P, 256>(stl, 3, IHNAV, IHDNAV, fixed::bind<P>(cell::IAZNAV, stl), eh, vertical_gains);
  if (navaid == kDeadReckoning) {
    detail::reckon_axis<P>(stl, 1, IXNAV, IXDNAV, fixed::bind<P>(cell::IVXAIR, stl), fixed::bind<P>(cell::IWNDX, stl));
    detail::reckon_axis<P>(stl, 2, IYNAV, IYDNAV, fixed::bind<P>(cell::IVYAIR, stl), fixed::bind<P>(cell::IWNDY, stl));
    return;
  }
  const bool mls = navaid == kMls, tacan = navaid == kTacan, vor = navaid == kVorDme;  // vor: VORDME's fix
  const auto x_fix = mls     ? fixed::bind<P>(cell::IXMLS, stl).read()
                     : tacan ? fixed::bind<P>(cell::IXTCN, stl).read()
                     : vor   ? fixed::bind<P>(cell::IXVDM, stl).read()
                             : fixed::bind<P>(cell::IXILS, stl).read();
  const auto y_fix = mls     ? fixed::bind<P>(cell::IYMLS, stl).read()
                     : tacan ? fixed::bind<P>(cell::IYTCN, stl).read()
                     : vor   ? fixed::bind<P>(cell::IYVDM, stl).read()
                             : fixed::bind<P>(cell::IYILS, stl).read();
  C ex = detail::horizontal_residual<P>(stl, 1, x_fix, IXNAV.read());
  C ey = detail::horizontal_residual<P>(stl, 2, y_fix, IYNAV.read());
  auto INAVFH = fixed::bind<P>(cell::INAVFH, stl);
  if (horizontal_switch) {
    const C gate = as<C>(fixed::bind<P>(cell::INAVGH, stl).read());
    if (detail::beyond<P>(ex, gate) || detail::beyond<P>(ey, gate))
      INAVFH = set_discrete<fixed::value_t<decltype(INAVFH)>>();
    else
      INAVFH = 0_c;
  }
  ex = detail::limited_residual<P>(detail::faded<P>(stl, INAVFH, ex));
  ey = detail::limited_residual<P>(detail::faded<P>(stl, INAVFH, ey));
  e(1) = as<fixed::value_t<decltype(e(1))>>(ex);
  e(2) = as<fixed::value_t<decltype(e(2))>>(ey);
  // vor: the VOR/DME on the TACAN's gains (gnc-notes C4: "TACAN/VORTAC horizontal").
  const int gains = mls ? kGainsMls : (tacan || vor ? kGainsTacan : kGainsIls);
  detail::filter_axis<P, 4096>(stl, 1, IXNAV, IXDNAV, fixed::bind<P>(cell::IAXNAV, stl), ex, gains);
  detail::filter_axis<P, 4096>(stl, 2, IYNAV, IYDNAV, fixed::bind<P>(cell::IAYNAV, stl), ey, gains);
}

template <fixed::policy P>
void inergm(fixed::CellBlock stl) {
  using namespace fixed::literals;
  namespace cell = sharp::stl;
  using detail::as;
  using detail::product;
  using C = detail::Counts<P>;
  const fixed::RoutineScope<P> routine{kInergm};
  const C vx = as<C>(fixed::bind<P>(cell::IXDNAV, stl).read());
  const C vy = as<C>(fixed::bind<P>(cell::IYDNAV, stl).read());
  const C vg = detail::square_root<C>(vx * vx + vy * vy);  // 64 per ft/s
  using Speed = fixed::value_t<decltype(fixed::bind<P>(cell::IVGNAV, stl))>;
  fixed::bind<P>(cell::IVGNAV, stl) = as<Speed>(product<4, C>(vg, 25_c));  // 100 per ft/s
  auto IGAMNV = fixed::bind<P>(cell::IGAMNV, stl);
  if (vg < C::template from_counts<16 * 64>()) {
    IGAMNV = 0_c;
    return;
  }
  // t = HDNAV / VG at 2**15, limited to 0.5; atan t = t (1 - s (1/3 - s/5)), s = t**2.
  const C t = limited(as<C>((as<C>(fixed::bind<P>(cell::IHDNAV, stl).read()) * 32768_c) / vg),
                      C::template from_counts<16384>());
  const C s = product<15, C>(t, t);
  const C inner = C::template from_counts<10923>() - product<15, C>(s, 6554_c);
  const C series = C::template from_counts<32768>() - product<15, C>(s, inner);
  const C atan = product<15, C>(t, series);
  IGAMNV = as<fixed::value_t<decltype(IGAMNV)>>(product<15, C>(atan, 20626_c));
}

SHARP_NEWFI_EXTERN(dircos);
SHARP_NEWFI_EXTERN(inerac);
SHARP_NEWFI_EXTERN(comfil);
SHARP_NEWFI_EXTERN(inergm);

}  // namespace sharp::avionics_fixed
