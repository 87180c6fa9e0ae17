#include "avionics-fixed/navcom.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(autonv);
SHARP_NEWFI_INSTANTIATE(frmto);
SHARP_NEWFI_INSTANTIATE(modoff);
SHARP_NEWFI_INSTANTIATE(navoff);
SHARP_NEWFI_INSTANTIATE(tesxan);

}  // namespace sharp::avionics_fixed
