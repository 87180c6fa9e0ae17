#include "avionics-fixed/ap4d.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(ap4dlt);
SHARP_NEWFI_INSTANTIATE(ap4dvt);
SHARP_NEWFI_INSTANTIATE(ap4dsp);

}  // namespace sharp::avionics_fixed
