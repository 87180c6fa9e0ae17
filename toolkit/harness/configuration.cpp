#include "harness/configuration.hpp"

namespace sharp::harness {

Form Configuration::form_of(std::string_view routine) const {
  const auto it = forms.find(routine);
  return it == forms.end() ? default_form : it->second;
}

Configuration Configuration::uniform(Form form) { return {std::string(form_name(form)), form, {}, {}}; }

}  // namespace sharp::harness
