#include "avionics-fixed/lateral.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(hdghld);
SHARP_NEWFI_INSTANTIATE(hdgsel);

}  // namespace sharp::avionics_fixed
