#include "avionics-fixed/vor.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(vortac);
SHARP_NEWFI_INSTANTIATE(vortry);
SHARP_NEWFI_INSTANTIATE(vordme);

}  // namespace sharp::avionics_fixed
