#include "avionics-float/limit.hpp"

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

void limit(FloatBlock c) { at(c, stl::IAL) = limited(at(c, stl::IAL), at(c, stl::IAU)); }

}  // namespace sharp::avionics_float
