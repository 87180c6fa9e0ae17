#include "avionics-float/engage.hpp"

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {

void engage(FloatBlock c) {
  at(c, stl::ISASEN) = 0;
  at(c, stl::IAPEN) = 0;
  if (!(at(c, stl::IMODE) > 0) || at(c, stl::IDS07) == 0) return;
  at(c, stl::ISASEN) = kSet;
  if (at(c, stl::IDS06) == 0) return;
  at(c, stl::IAPEN) = kSet;
}

}  // namespace sharp::avionics_float
