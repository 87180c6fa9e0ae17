#pragma once
// The static call graph of an image: which address a call word enters. The budget's code-word count
// (docs/budget.md) follows it from a routine to every routine it can call, across banks too.

#include <cstdint>
#include <optional>

#include "image/image.hpp"
#include "isa/machine.hpp"

namespace sharp::assembler {

// The entry a code word calls: RJP y enters y in the bank of the word (the bank of P); IRJP y enters
// the whole 18-bit address held in word y of that bank, so an address constant (CON'ROUTINE) makes a
// call into any bank. None for any other word, for IRJPB (its word depends on B), and for an IRJP
// whose address word the image does not hold.
std::optional<std::uint32_t> call_target(const image::Image& image, std::uint32_t address,
                                         const isa::MachineConfig& machine);

}  // namespace sharp::assembler
