#pragma once
// The approach area's registration (program_approach.cpp, docs/approach.md): PAMLS and FLARE in
// their three forms, their place in STLEXC's frame (after the vertical modes) and their BLOCK DATA.
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

// Called after GOARND, before the lateral modes: the glide slope (IPMODE 14) and the flare (17).
Area approach_area();

}  // namespace sharp::stoland
