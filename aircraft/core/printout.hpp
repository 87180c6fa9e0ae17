#pragma once
// The initial-condition print-out of the report's PRNT 3 command (Tables 4.1 and 4.3, "C-8 INITIAL
// CONDITION PRINTOUT"): the same mnemonics, units and FORTRAN E-format numbers (0.1229E 03).

#include <string>

#include "aircraft/core/aircraft.hpp"

namespace sharp::aircraft {

// The print-out of a state with its evaluation (forces, moments, coefficients) and air motion.
std::string initial_condition_printout(const AircraftModel& model, const AircraftState& state,
                                       const Evaluation& evaluation, const AirMotion& air);

// A number as the report's FORTRAN E15.4 prints it: 0.1229E 03, -0.8260E 01, 0.0000 (also for
// magnitudes below 1e-9, the residue of a balance solved to machine precision).
std::string fortran_e(double value);

}  // namespace sharp::aircraft
