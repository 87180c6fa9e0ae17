#pragma once
// Errors the toolkit reports to its user. Every bad input ends in one of these, caught by the CLI,
// printed, and turned into a non-zero exit.

#include <stdexcept>
#include <string>

namespace sharp {

// A problem with the user's input or request, with no better place to point at.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A place in a user's file: 1-based line and column (0 = unknown).
struct SourcePos {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const {
    // Appended piecewise: GCC 12 at -O3 reports a false -Wrestrict for ":" + std::to_string(n).
    std::string s = file;
    if (line > 0) s.append(":").append(std::to_string(line));
    if (line > 0 && column > 0) s.append(":").append(std::to_string(column));
    return s;
  }
};

// An error at a place in a file: "file:line:column: message".
class SourceError : public Error {
 public:
  SourceError(SourcePos pos, const std::string& message)
      : Error(pos.str() + ": " + message), pos_(std::move(pos)), message_(message) {}
  const SourcePos& pos() const { return pos_; }
  const std::string& message() const { return message_; }

 private:
  SourcePos pos_;
  std::string message_;
};

}  // namespace sharp
