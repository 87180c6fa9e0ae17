#pragma once
// Reading the navaid and sensor error tables of a scenario (harness/navaid_errors.hpp) from TOML.
#include <toml++/toml.h>

#include "harness/navaid_errors.hpp"

namespace sharp::harness {

// The [environment] table's mls, tacan and sensors subtables, if any, into `e`; sharp::SourceError at
// the offending key or value, or at the table whose terms the environment refuses.
void read_errors(const toml::table& environment, NavaidErrors& e);

}  // namespace sharp::harness
