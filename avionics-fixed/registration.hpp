#pragma once
// What the registration of the STOLAND routines shares (program.cpp and the program_<area>.cpp of
// each autopilot area): a routine's spec from its three forms, and an area's routines with their
// place in STLEXC's frame and their BLOCK DATA.

#include <string_view>
#include <utility>
#include <vector>

#include "harness/routine.hpp"

namespace sharp::stoland {

inline constexpr double kDiscrete = -1;  // a discrete draws -1 or 0

// harness::Tolerance::open_in_lockstep of the autopilot's integrals and the commands that add them.
inline constexpr std::string_view kOpenInLockstep =
    "its loop closes through the aircraft: in lockstep the follower integrates the flying form's residual error "
    "open loop, without a bound of its own (the independent flights' trajectories judge it)";

// Where a routine's three forms are, for the reports.
struct Files {
  std::string_view float_source, fixed_source, listing;
};

// A routine's spec without its cells, which the caller adds.
harness::RoutineSpec spec(std::string_view name, std::string_view description,
                          void (*floating)(harness::FloatBlock), harness::FixedForm fixed, const Files& files);

// A routine of the program by name (sharp::Error when it is not registered), for the closed-loop
// bounds derived once every routine is; its tolerance for a cell (added, with no bound of its own,
// when it declares none), and that tolerance's closed-loop bound set.
harness::RoutineSpec& registered(harness::Program& p, std::string_view name);
harness::Tolerance& declared(harness::RoutineSpec& r, std::string_view cell);
void set_loop(harness::RoutineSpec& r, std::string_view cell, double lsb, std::string_view why);
// One count of an STL cell (a name, alias or ARRAY(i)) in its physical unit: the bounds' conversions.
double cell_lsb(std::string_view cell);

// One area of the autopilot (docs/autopilot.md): its routines, the names of those STLEXC calls in
// the order it calls them, and the BLOCK DATA of its gains (cell number -> value in physical units).
struct Area {
  std::vector<harness::RoutineSpec> routines;
  std::vector<std::string_view> frame;
  std::vector<std::pair<int, double>> block_data;
};

// Called after ENGAGE, before the autopilot areas: the MLS and TACAN solutions and the navaid
// selection (program_navigation.cpp).
Area navigation_area();
// Called after ENGAGE: MODEIL and APEXEC (program_modes.cpp).
Area modes_area();
// Called after APEXEC, before PITATT: altitude, flight-path angle, go-around pitch (program_vertical.cpp).
Area vertical_area();
// Called after the vertical modes, before PITATT: heading hold and select (program_lateral.cpp).
Area lateral_area();
// Called after RYSAS: the autothrottle, its servo loop and the flaps (program_speed.cpp).
Area speed_area();

// A routine `sharp new-routine` added (program_user.cpp, docs/new-routine.md): STLEXC calls it right
// after the routine `after` names.
struct Placed {
  std::string_view after;
  harness::RoutineSpec routine;
};
std::vector<Placed> user_routines();

}  // namespace sharp::stoland
