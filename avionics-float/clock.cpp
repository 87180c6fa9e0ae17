#include "avionics-float/clock.hpp"

#include "avionics-float/block.hpp"

namespace sharp::avionics_float {
namespace {

void count_down(double& counter, double& flag, double frames) {
  flag = 0;
  counter = counter - 1;
  if (counter > 0) return;
  counter = frames;
  flag = kSet;
}

}  // namespace

void clock(FloatBlock c) {
  count_down(at(c, stl::ICLOK2), at(c, stl::IFLAG), 2);
  count_down(at(c, stl::ICLOK1), at(c, stl::IFLAG1), 20);
}

}  // namespace sharp::avionics_float
