#pragma once
// What a NEWFI value does besides computing: the policy is part of its type, so a routine is written
// once and instantiated per policy, and values of different policies cannot be mixed.
//
// Two independent choices compose into a policy:
//   - on overflow: continue with the machine's own result silently (wrap), record it in the trace
//     context and continue with the machine's result (record), or throw (trap);
//   - instrumentation: per-variable ranges and per-routine 1819A operation counts, or none.
// `untraced` has neither and compiles to plain integer code on the machine words.

#include <concepts>
#include <cstdint>
#include <source_location>
#include <type_traits>

namespace sharp::fixed {

enum class OnOverflow : std::uint8_t { wrap, record, trap };

template <OnOverflow Action, bool Instrumented>
struct Policy {
  static constexpr OnOverflow on_overflow = Action;
  static constexpr bool instrumented = Instrumented;
  // Operations that can overflow capture the statement's std::source_location.
  static constexpr bool locates = Action != OnOverflow::wrap;
  // Values carry provenance (operand origin, pending overflow records) for the trace context.
  static constexpr bool uses_context = Action == OnOverflow::record || Instrumented;
};

using untraced = Policy<OnOverflow::wrap, false>;
using counted = Policy<OnOverflow::wrap, true>;     // ranges and op counts, overflow unreported
using recording = Policy<OnOverflow::record, true>;
using trapping = Policy<OnOverflow::trap, true>;

template <class P>
concept policy = std::same_as<P, Policy<P::on_overflow, P::instrumented>>;

// An operand together with the place of the statement it appears in. Operators whose policy
// locates take their left operand as Located<T>: the implicit conversion's default argument
// captures the caller's source location (operators themselves cannot have default arguments).
template <class T>
struct Located {
  template <class U>
    requires std::convertible_to<const U&, T>
  Located(const U& u, std::source_location where_ = std::source_location::current())  // NOLINT
      : value(u), where(where_) {}
  T value;
  std::source_location where;
};

template <class T, class P>
using operand_t = std::conditional_t<P::locates, Located<T>, T>;

template <class T>
constexpr const T& value_of(const T& v) {
  return v;
}
template <class T>
constexpr const T& value_of(const Located<T>& v) {
  return v.value;
}
template <class T>
constexpr std::source_location where_of(const T&) {
  return {};
}
template <class T>
constexpr std::source_location where_of(const Located<T>& v) {
  return v.where;
}

}  // namespace sharp::fixed
