#pragma once
// What each BASIC, BTYPE and ITYPE cell the report names does in a deck: one table (cells.def).
#include <span>
#include <string_view>

#include "deck/deck.hpp"

namespace sharp::deck {

enum class Use : unsigned char {
  trim_veq, trim_psi, trim_gamma, trim_gamma_h, runway_elevation, trim_x, trim_y, trim_height, trim_flaps, trim_gear,
  trim_deltrim_min, trim_deltrim_max, trim_pclp_min, trim_pclp_max, trim_theta_min, trim_theta_max,
  gear_nose_z, gear_main_z,
  wind_speed, wind_to_mag, wind_from_runway, wind_select, turbulence, error_term, dynamic_print, time_history, close_tape, blade_stop,
  solved, accepted, computed, fixed_data, pending,
};

struct CellInfo {
  Common common;
  int index;
  std::string_view name;
  Use use;
  std::string_view meaning;
  std::string_view evidence;
  std::string_view term = {};  // error_term: the scenario's navaid error term it sets (navaid_errors.hpp)
};

std::span<const CellInfo> cell_table();
// The row of A(n), IA(n), BT(n) or IB(n); nullptr when the report names no such cell.
const CellInfo* find_cell(Common common, int index);
// The row that sets this trim field (the input echo of a scenario names its deck cell).
const CellInfo* cell_for(Use use);

}  // namespace sharp::deck
