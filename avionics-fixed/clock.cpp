#include "avionics-fixed/clock.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(clock);

}  // namespace sharp::avionics_fixed
