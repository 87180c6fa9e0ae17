#include "avionics-fixed/limit.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(limit);

}  // namespace sharp::avionics_fixed
