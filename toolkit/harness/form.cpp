#include "harness/form.hpp"

#include <string>

#include "support/error.hpp"

namespace sharp::harness {

std::string_view form_name(Form form) {
  switch (form) {
    case Form::floating: return "float";
    case Form::fixed: return "fixed";
    case Form::emulated: return "1819";
  }
  return "?";
}

Form parse_form(std::string_view text) {
  for (Form f : kForms)
    if (form_name(f) == text) return f;
  throw Error("unknown form '" + std::string(text) + "' (the forms are float, fixed and 1819)");
}

}  // namespace sharp::harness
