#include "avionics-fixed/modes.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(modeil);
SHARP_NEWFI_INSTANTIATE(apexec);

}  // namespace sharp::avionics_fixed
