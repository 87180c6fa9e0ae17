#include "avionics-fixed/vertical.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(althld);
SHARP_NEWFI_INSTANTIATE(altsel);
SHARP_NEWFI_INSTANTIATE(fpahld);
SHARP_NEWFI_INSTANTIATE(fpasel);
SHARP_NEWFI_INSTANTIATE(goarnd);

}  // namespace sharp::avionics_fixed
