#pragma once
// NEWFI: the scaled-integer types with overflow tracing (docs/scaled-types.md).
#include "fixed/convert.hpp"   // IWYU pragma: export
#include "fixed/policy.hpp"    // IWYU pragma: export
#include "fixed/scaled.hpp"    // IWYU pragma: export
#include "fixed/trace.hpp"     // IWYU pragma: export
#include "fixed/units.hpp"     // IWYU pragma: export
#include "fixed/variable.hpp"  // IWYU pragma: export
