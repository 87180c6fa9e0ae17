#pragma once
// Named variables: a Cell is the descriptor of one variable of a common block (its name, its cell
// number, and through its type its scale and unit), and a Variable is that cell bound to storage.
// Reading a Variable is a load from memory, assigning to it a store; for instrumented policies the
// reads and writes feed the variable's range, and a store gives its name to the overflow records of
// the value stored. This is how a NEWFI routine reads like its FORTRAN: the EQUIVALENCE of Fig. 2.3
// becomes bind() calls, and the statements are unchanged. A CellArray is a named array of cells;
// bind_array() gives its elements as Variables, indexed from 1 as FORTRAN does.

#include <span>
#include <string_view>

#include <fmt/format.h>

#include "fixed/convert.hpp"
#include "fixed/scaled.hpp"
#include "fixed/trace.hpp"
#include "support/error.hpp"
#include "word/word.hpp"

namespace sharp::fixed {

template <class A, class B>
concept same_quantity = std::same_as<typename A::scale, typename B::scale> &&
                        std::same_as<typename A::unit, typename B::unit>;

// The descriptor of a variable holding a Q (a Scaled type; its policy does not matter).
template <class Q>
  requires is_scaled<Q>::value
struct Cell : CellInfo {
  using quantity = Q;
  constexpr Cell(std::string_view name_, int number_)
      : CellInfo{name_, number_, Q::unit::symbol, Q::scale::num, Q::scale::den} {}
};

// The descriptor of an array of N variables holding Q, IDZG(14) of the STL common: the cell number
// is that of the first element. Its elements share the one descriptor (and so one range in a trace).
template <class Q, std::size_t N>
  requires is_scaled<Q>::value && (N > 0)
struct CellArray : CellInfo {
  using quantity = Q;
  static constexpr std::size_t size = N;
  constexpr CellArray(std::string_view name_, int first_)
      : CellInfo{name_, first_, Q::unit::symbol, Q::scale::num, Q::scale::den} {}
  constexpr int first() const { return number; }
  constexpr int last() const { return number + static_cast<int>(N) - 1; }
};

// A common block: FORTRAN's IA(1..n) as machine words.
using CellBlock = std::span<word::Word>;

template <class T>
  requires is_scaled<T>::value
class Variable {
 public:
  using value_type = T;
  using policy = typename T::policy;

  template <class Q>
    requires same_quantity<Q, T>
  Variable(const Cell<Q>& cell, word::Word& storage) : cell_(&cell), storage_(&storage) {}

  // Copies bind the same cell; assignment stores a value, as with a reference.
  Variable(const Variable&) = default;
  Variable& operator=(const Variable& other) { return *this = other.read(); }
  Variable& operator=(const T& value) {
    store(value);
    return *this;
  }
  Variable& operator=(Constant<0>) { return *this = T{}; }

  operator T() const { return read(); }  // NOLINT: a variable reads as its value
  T read() const {
    if constexpr (policy::instrumented) detail::Access::observe(*cell_, *storage_, false, slot_);
    return T::from_word(*storage_);
  }

  const CellInfo& cell() const { return *cell_; }
  // The executive's view of the cell: no counts, no ranges.
  word::Word word() const { return *storage_; }
  void set_word(word::Word w) { *storage_ = w; }
  void scaln(double physical) {
    using S = typename T::scale;
    *storage_ = detail::scale_to_word(physical, {S::num, S::den, T::unit::symbol, cell_->name});
  }
  double uscal() const { return detail::word_to_physical(*storage_, T::scale::num, T::scale::den); }

 private:
  template <class, std::size_t>
  friend class ArrayVariable;
  // An element of an array, known by the array's descriptor (the array checked the quantity).
  Variable(const CellInfo& array, word::Word& element) : cell_(&array), storage_(&element) {}

  void store(const T& value) {
    if constexpr (policy::instrumented) detail::charge_store(detail::Ops::origin(value), value.word());
    *storage_ = value.word();
    if constexpr (policy::instrumented) detail::Access::observe(*cell_, value.word(), true, slot_);
    if constexpr (policy::on_overflow == OnOverflow::record)
      detail::Access::attribute(detail::Ops::meta(value).pending, *cell_);
  }

  const CellInfo* cell_;
  word::Word* storage_;
  [[no_unique_address]] mutable std::conditional_t<policy::instrumented, detail::RangeSlot, detail::Empty> slot_{};
};

namespace detail {
[[noreturn]] inline void cell_outside(const CellInfo& cell, std::size_t size) {
  throw Error(fmt::format("{} is cell {}, outside the {}-word common block", cell.name, cell.number, size));
}
[[noreturn]] inline void array_outside(const CellInfo& array, std::size_t count, std::size_t size) {
  throw Error(fmt::format("{}({}) is cells {}..{}, outside the {}-word common block", array.name, count, array.number,
                          static_cast<std::size_t>(array.number) + count - 1, size));
}
[[noreturn]] inline void index_outside(const CellInfo& array, std::size_t count, int index) {
  throw Error(fmt::format("{}({}) is outside the array {}(1..{})", array.name, index, array.name, count));
}
}  // namespace detail

// The variable of `cell` in `block` (cells are numbered from 1, as FORTRAN indexes IA), with the
// policy the routine is instantiated for.
template <class P, class Q>
Variable<typename Q::template with_policy<P>> bind(const Cell<Q>& cell, CellBlock block) {
  if (cell.number < 1 || static_cast<std::size_t>(cell.number) > block.size()) detail::cell_outside(cell, block.size());
  return {cell, block[static_cast<std::size_t>(cell.number) - 1]};
}

// An array bound to its block: element k (1-based, as FORTRAN indexes it) is a Variable.
template <class T, std::size_t N>
class ArrayVariable {
 public:
  template <class Q>
    requires same_quantity<Q, T>
  ArrayVariable(const CellArray<Q, N>& array, std::span<word::Word, N> words) : array_(&array), words_(words) {}

  // IDZG(5) is array(5); an index outside 1..N is a sharp::Error naming the array.
  Variable<T> operator()(int index) const {
    if (index < 1 || static_cast<std::size_t>(index) > N) detail::index_outside(*array_, N, index);
    return Variable<T>(*array_, words_[static_cast<std::size_t>(index) - 1]);
  }
  static constexpr std::size_t size() { return N; }
  const CellInfo& cell() const { return *array_; }

 private:
  const CellInfo* array_;
  std::span<word::Word, N> words_;
};

template <class P, class Q, std::size_t N>
ArrayVariable<typename Q::template with_policy<P>, N> bind_array(const CellArray<Q, N>& array, CellBlock block) {
  if (array.first() < 1 || static_cast<std::size_t>(array.last()) > block.size())
    detail::array_outside(array, N, block.size());
  return {array, block.subspan(static_cast<std::size_t>(array.first()) - 1).template first<N>()};
}

}  // namespace sharp::fixed
