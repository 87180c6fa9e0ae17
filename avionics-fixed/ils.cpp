#include "avionics-fixed/ils.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(vhfils);
SHARP_NEWFI_INSTANTIATE(sbils);

}  // namespace sharp::avionics_fixed
