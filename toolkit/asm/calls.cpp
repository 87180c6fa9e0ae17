#include "asm/calls.hpp"

namespace sharp::assembler {

std::optional<std::uint32_t> call_target(const image::Image& image, std::uint32_t address,
                                         const isa::MachineConfig& machine) {
  const auto word = image.words.find(address);
  if (word == image.words.end() || image.kinds.contains(address)) return std::nullopt;
  const isa::Instruction* in = isa::decode(word->second);
  if (!in || in->indexed || (in->op != isa::Op::RJP && in->op != isa::Op::IRJP)) return std::nullopt;
  const std::uint32_t y = address / machine.bank_words * machine.bank_words + isa::y_field(word->second);
  if (in->op == isa::Op::RJP) return y;
  const auto pointer = image.words.find(y);
  if (pointer == image.words.end()) return std::nullopt;
  return pointer->second.bits();
}

}  // namespace sharp::assembler
