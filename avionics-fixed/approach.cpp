#include "avionics-fixed/approach.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(pamls);
SHARP_NEWFI_INSTANTIATE(flare);

}  // namespace sharp::avionics_fixed
