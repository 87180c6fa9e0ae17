// SCAFFOLD (lead): replaced by the lateral area's registration.
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

Area lateral_area() { return {}; }

}  // namespace sharp::stoland
