#include "latint.hpp"

namespace sharp::avionics_fixed {

template void latint<fixed::untraced>(fixed::CellBlock);
template void latint<fixed::recording>(fixed::CellBlock);
template void latint<fixed::trapping>(fixed::CellBlock);

}  // namespace sharp::avionics_fixed
