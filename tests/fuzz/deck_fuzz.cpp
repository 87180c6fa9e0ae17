// Any text is a deck or a SourceError with a position inside the text: never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "deck/deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)sharp::deck::looks_like_deck(text);
  try {
    (void)sharp::deck::parse_deck(text, "fuzz.deck");
  } catch (const sharp::SourceError& e) {
    if (e.pos().line < 1 || e.pos().column < 1) std::abort();  // every fault has its place
  }
  return 0;
}
