#include "avionics-fixed/locapp.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(rmls);
SHARP_NEWFI_INSTANTIATE(loct);
SHARP_NEWFI_INSTANTIATE(decrab);

}  // namespace sharp::avionics_fixed
