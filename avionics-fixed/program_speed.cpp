// SCAFFOLD (lead): replaced by the speed area's registration.
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

Area speed_area() { return {}; }

}  // namespace sharp::stoland
