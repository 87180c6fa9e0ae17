#include "avionics-fixed/navigation.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(sblgsn);
SHARP_NEWFI_INSTANTIATE(sblgsn_historical);
SHARP_NEWFI_INSTANTIATE(vldnav);
SHARP_NEWFI_INSTANTIATE(tacan);
SHARP_NEWFI_INSTANTIATE(mlstry);
SHARP_NEWFI_INSTANTIATE(tactry);

}  // namespace sharp::avionics_fixed
