#pragma once
// Small programs for the emulator tests, built in memory from the instruction table.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "emu/machine.hpp"
#include "image/image.hpp"
#include "isa/isa.hpp"
#include "word/word.hpp"

namespace sharp::emu::test {

// The word for `mnemonic` with operand field `field` (y, or k for format III).
inline word::Word op(std::string_view mnemonic, unsigned field = 0) {
  const isa::Instruction* in = isa::find(mnemonic);
  if (in == nullptr) throw std::logic_error("no such mnemonic");
  return isa::encode(*in, field);
}

// A K-form constant field.
inline unsigned k(std::int64_t v) { return *word::constant_field(v); }

inline word::Word w(std::int64_t v) { return *word::Word::from_int(v); }

// Builds an image word by word from an origin.
class ImageBuilder {
 public:
  explicit ImageBuilder(std::uint32_t origin) : next_(origin) {}
  ImageBuilder& at(std::uint32_t address) {
    next_ = address;
    return *this;
  }
  ImageBuilder& emit(word::Word word) {
    image_.words[next_++] = word;
    return *this;
  }
  ImageBuilder& emit(std::string_view mnemonic, unsigned field = 0) { return emit(op(mnemonic, field)); }
  ImageBuilder& label(std::string name, image::SymbolKind kind = image::SymbolKind::code) {
    image_.symbols.push_back({std::move(name), next_, kind});
    return *this;
  }
  ImageBuilder& symbol(std::string name, std::uint32_t value,
                       image::SymbolKind kind = image::SymbolKind::data) {
    image_.symbols.push_back({std::move(name), value, kind});
    return *this;
  }
  ImageBuilder& routine(std::string name, std::uint32_t entry, std::uint32_t last) {
    image_.routines.push_back({std::move(name), entry, last});
    return *this;
  }
  std::uint32_t here() const { return next_; }
  const image::Image& image() const { return image_; }

 private:
  image::Image image_;
  std::uint32_t next_;
};

// The unconditional stop that ends the test programs.
inline word::Word halt() { return op("STOP", 040); }

// Loads `b`'s image, sets P to `start` and runs until a stop, at most `max` instructions.
inline Stop run_from(Machine& m, const ImageBuilder& b, std::uint32_t start,
                     std::uint64_t max = 100000) {
  m.load(b.image());
  m.set_p(start);
  return m.run({.instructions = max});
}

// Fig. 2.2 of the report: LATINT at 2340 of bank `code_bank`, its operands at the listing's y
// addresses in bank `data_bank` (reached through SR when the banks differ).
struct LatintLayout {
  std::uint32_t code_bank = 1;
  std::uint32_t data_bank = 1;
};

inline image::Image latint_image(LatintLayout layout = {}) {
  const std::uint32_t code = layout.code_bank * 010000;
  const std::uint32_t data = layout.data_bank * 010000;
  ImageBuilder b(code + 02340);
  b.symbol("DZG5", data + 01161).symbol("ZG5", data + 01255).symbol("HORNAV", data + 01631);
  b.symbol("LATD2", data + 01770).symbol("PHICOM", data + 02003);
  b.symbol("D1000", data + 04230, image::SymbolKind::constant);
  b.label("LATINT").emit(word::Word::plus_zero());
  b.emit("STRAL", 01161).emit("ENTAL", 01255).emit("MULAL", 01770).emit("DIVAL", 04230);
  b.emit("ADDAL", 02003).emit("STRAL", 02003).emit("JPALP", 02351).emit("CPAL");
  b.emit("ADDALK", k(-1800)).emit("JPALP", 02355).emit("ENTAL", 01631).emit("JPALNZ", 02356);
  b.label("CLRLIN").emit("STRZ", 01161).emit("IJP", 02340);
  b.routine("LATINT", code + 02340, code + 02356);
  b.at(data + 04230).emit(w(1000));
  return b.image();
}

}  // namespace sharp::emu::test
