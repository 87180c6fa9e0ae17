#include "isa/isa.hpp"

namespace sharp::isa {

std::string_view basis_name(Basis b) {
  switch (b) {
    case Basis::listing: return "E";
    case Basis::analogy: return "A";
    case Basis::uncertain: return "U";
  }
  return "?";
}

std::string_view operand_name(Operand o) {
  switch (o) {
    case Operand::memory: return "memory";
    case Operand::constant: return "constant";
    case Operand::count: return "count";
    case Operand::none: return "none";
  }
  return "?";
}

}  // namespace sharp::isa
