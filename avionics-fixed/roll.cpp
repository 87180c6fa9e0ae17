#include "avionics-fixed/roll.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(rolatt);
SHARP_NEWFI_INSTANTIATE(rysas);

}  // namespace sharp::avionics_fixed
