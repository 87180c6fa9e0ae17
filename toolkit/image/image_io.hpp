#pragma once
// The text form of a memory image (docs/assembler.md, "Image format"): one record per line, words
// and addresses in octal, so an image can be read, diffed and edited by hand, and reads back to the
// identical Image.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

#include "image/image.hpp"

namespace sharp::image {

inline constexpr std::string_view kFormatHeader = "sharp-1819a-image 1";

// Writes `image` in the text format. Throws sharp::Error if the image cannot be represented
// (a name with blanks or quotes, a kind for an address that holds no word, a value beyond 18 bits).
void write(std::ostream& out, const Image& image);
std::string to_text(const Image& image);
void save(const Image& image, const std::filesystem::path& path);

// Reads the text format; a malformed line is a sharp::SourceError at `file_name`:line:column.
Image parse(std::string_view text, const std::string& file_name);
Image load(const std::filesystem::path& path);  // sharp::Error if the file cannot be read

}  // namespace sharp::image
