#include "avionics-float/integ.hpp"

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {
namespace {

template <class Z, class DZ, class Y>
void integrate(FloatBlock c, const Z& z, const DZ& dz, const Y& y, double gain) {
  for (int i = static_cast<int>(Z::size); i >= 1; --i) {
    const double sum = element(c, z, i) + element(c, dz, i) * gain;
    const double limit = element(c, y, i);
    element(c, z, i) = limit == 0 ? sum : limited(sum, limit);
  }
}

}  // namespace

void integg(FloatBlock c) { integrate(c, stl::IZG, stl::IDZG, stl::IYG, 1.0); }
void integn(FloatBlock c) { integrate(c, stl::IZN, stl::IDZN, stl::IYN, 1.0); }
void integc(FloatBlock c) { integrate(c, stl::IZC, stl::IDZC, stl::IYC, 0.1); }

}  // namespace sharp::avionics_float
