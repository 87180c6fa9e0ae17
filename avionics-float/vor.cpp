#include "avionics-float/vor.hpp"

#include "avionics-float/block.hpp"
#include "avionics-float/navigation.hpp"

namespace sharp::avionics_float {

namespace {
namespace cell = stl;
}  // namespace

void vortac(FloatBlock c) {
  const bool tacan_range = at(c, cell::IVRTAC) != 0 && at(c, cell::IDS13) == 0;
  at(c, cell::IVRRNG) = tacan_range ? at(c, cell::ITCRNG) : at(c, cell::IVDRNG);
  at(c, cell::IVRRVL) = tacan_range || at(c, cell::IDS01) != 0 ? kSet : 0;
}

void vortry(FloatBlock c) { at(c, cell::IVOROK) = at(c, cell::IDS02) != 0 && at(c, cell::IVRRVL) != 0 ? kSet : 0; }

void vordme(FloatBlock c) {
  if (at(c, cell::IVOROK) == 0) return;
  station_fix(c, {cell::IVRBRG, cell::IVRRNG, cell::IXVOR, cell::IYVOR, cell::IHVOR, cell::IVRSIN, cell::IVRCOS,
                  cell::IVRHOR, cell::IXVDM, cell::IYVDM});
}

}  // namespace sharp::avionics_float
