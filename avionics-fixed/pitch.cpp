#include "avionics-fixed/pitch.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(pitatt);
SHARP_NEWFI_INSTANTIATE(pitsas);

}  // namespace sharp::avionics_fixed
