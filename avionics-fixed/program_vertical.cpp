// SCAFFOLD (lead): replaced by the vertical area's registration.
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

Area vertical_area() { return {}; }

}  // namespace sharp::stoland
