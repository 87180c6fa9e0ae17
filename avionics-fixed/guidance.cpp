#include "avionics-fixed/guidance.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(wpintz);

}  // namespace sharp::avionics_fixed
