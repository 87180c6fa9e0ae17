#pragma once
// The texts `sharp new-routine` writes for a plan: the three forms, the registration, the cell
// lines, STLEXC's call, the build lines, the test and the docs page. Each computes the same
// placeholder law (plan.hpp), so the three forms agree to the bit until the law is written.
#include <string>

#include "scaffold/plan.hpp"

namespace sharp::scaffold::forms {

std::string float_header(const Plan& p);
std::string float_source(const Plan& p);
std::string fixed_header(const Plan& p);
std::string fixed_source(const Plan& p);
std::string listing(const Plan& p);

std::string cell_lines(const Plan& p);     // for stl_user_cells.def
std::string includes(const Plan& p);       // for program_user.cpp
std::string registration(const Plan& p);   // for program_user.cpp
std::string place(const Plan& p);          // for program_user.cpp
std::string call(const Plan& p);           // for stlexc.s, after the RJP of p.after
std::string test(const Plan& p);           // tests/routines/<stem>.cpp
std::string docs_page(const Plan& p);      // docs/routines/<stem>.md

}  // namespace sharp::scaffold::forms
