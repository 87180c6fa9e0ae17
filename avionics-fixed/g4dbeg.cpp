#include "avionics-fixed/g4dbeg.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(g4dbeg);

}  // namespace sharp::avionics_fixed
