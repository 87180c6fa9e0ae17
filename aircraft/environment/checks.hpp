#pragma once
// Configuration and input checks. Every bad parameter or non-finite aircraft state becomes a
// sharp::Error that names it, before it can reach a filter or a square root.

#include <string_view>

#include "aircraft/state.hpp"

namespace sharp::aircraft::environment {

void require_finite(std::string_view what, double value);
void require_nonnegative(std::string_view what, double value);  // finite and >= 0
void require_positive(std::string_view what, double value);     // finite and > 0
void require_at_most(std::string_view what, double value, double limit);  // finite and <= limit

// The step of a model update: finite and > 0.
void require_step(double dt_s);

// Every field of the aircraft state is finite.
void require_finite(const Kinematics& k);

}  // namespace sharp::aircraft::environment
