#pragma once
// The report's SVG charts. Each is one <svg class="plot"> element whose drawn marks carry the class
// "data", which the page's self-check counts (docs/reports.md).

#include <string>

#include "report/document.hpp"

namespace sharp::report {

// Plot area width in pixels: also the number of columns a long time history is thinned to.
inline constexpr std::size_t plot_columns = 680;

// One variable's time history, every configuration overlaid, with legend and axes in its unit.
std::string trajectory_plot(const Document& d, const Variable& v);
// A bank's words (code / constant / data) and each of its routines', against the bank's capacity.
std::string core_bank_chart(const Core& core, const CoreBank& bank);
// Every configuration's frame time (mean bar, min..max whisker) against the frame budget.
std::string frame_cycles_chart(const Cycles& cycles);
// One configuration's time per routine call (mean bar, min..max whisker).
std::string routine_cycles_chart(const ConfigCycles& config);

}  // namespace sharp::report
