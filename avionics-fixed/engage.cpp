#include "avionics-fixed/engage.hpp"

namespace sharp::avionics_fixed {

SHARP_NEWFI_INSTANTIATE(engage);

}  // namespace sharp::avionics_fixed
