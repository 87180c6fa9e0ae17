#include "avionics-fixed/integ.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(integg);
SHARP_NEWFI_INSTANTIATE(integn);
SHARP_NEWFI_INSTANTIATE(integc);

}  // namespace sharp::avionics_fixed
