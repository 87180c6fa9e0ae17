#include "avionics-fixed/wind.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(airacc);
SHARP_NEWFI_INSTANTIATE(wind);
SHARP_NEWFI_INSTANTIATE(ilswnd);

}  // namespace sharp::avionics_fixed
