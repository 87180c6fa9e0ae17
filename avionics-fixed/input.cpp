#include "avionics-fixed/input.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(input);

}  // namespace sharp::avionics_fixed
