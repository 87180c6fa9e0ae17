#include "avionics-fixed/speed.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(tass);
SHARP_NEWFI_INSTANTIATE(tash);
SHARP_NEWFI_INSTANTIATE(flaps);

}  // namespace sharp::avionics_fixed
