#include "avionics-fixed/navfilter.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(dircos);
SHARP_NEWFI_INSTANTIATE(inerac);
SHARP_NEWFI_INSTANTIATE(comfil);
SHARP_NEWFI_INSTANTIATE(inergm);

}  // namespace sharp::avionics_fixed
