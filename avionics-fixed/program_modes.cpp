// SCAFFOLD (lead): replaced by the modes area's registration.
#include "avionics-fixed/registration.hpp"

namespace sharp::stoland {

Area modes_area() { return {}; }

}  // namespace sharp::stoland
