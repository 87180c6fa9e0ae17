#pragma once
// The trace context of NEWFI code: overflow records, per-variable ranges and per-routine 1819A
// operation counts. A context is an explicit object; the code under test finds it through a
// thread_local pointer that a Scope installs for its lifetime, so each thread (each Monte Carlo
// run) traces into its own context and results are deterministic.

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <source_location>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fixed/policy.hpp"
#include "isa/isa.hpp"
#include "support/error.hpp"
#include "word/word.hpp"

namespace sharp::fixed {

// The identity of a named variable: the name and STL common cell it is known by, and the scale and
// unit its type gives it. Traces and ranges are keyed by the descriptor, which must outlive them.
struct CellInfo {
  std::string_view name;
  int number = 0;  // FORTRAN index into its common block (1-based); 0 when not in a block
  std::string_view unit;
  std::intmax_t scale_num = 1;  // counts per unit, as a ratio
  std::intmax_t scale_den = 1;
};

// A routine whose operations are counted separately (the descriptor outlives the context).
struct Routine {
  std::string_view name;
};

enum class Operation : std::uint8_t { add, subtract, divide, divide_by_zero, shift_left, narrow, round };
std::string_view operation_name(Operation op);

struct Operand {
  std::int64_t value = 0;   // the value the pattern stands for (-0 reads 0)
  std::uint64_t bits = 0;   // the raw pattern
  bool wide = false;        // a 36-bit accumulator, else an 18-bit word
  static Operand of(word::Word w) { return {w.value(), w.bits(), false}; }
  static Operand of(word::Accumulator a) { return {a.value(), a.bits(), true}; }
};

// One operation whose true result left its register (or overflowed a divide).
struct Overflow {
  Operation operation = Operation::add;
  Operand lhs;
  Operand rhs;
  bool binary = true;
  Operand result;  // the machine's own result, which record policies continue with
  std::source_location where;
  std::uint64_t frame = 0;
  std::string routine;   // the counted routine it happened in; empty at top level
  std::string variable;  // the named variable its result was stored to; empty until then
  std::string describe() const;
};

// Thrown by the trap policy at the overflowing operation.
class OverflowTrap : public Error {
 public:
  explicit OverflowTrap(Overflow o) : Error("overflow trap: " + o.describe()), overflow_(std::move(o)) {}
  const Overflow& overflow() const { return overflow_; }

 private:
  Overflow overflow_;
};

// The observed values of one named variable (read or written by instrumented code).
struct Range {
  const CellInfo* key = nullptr;  // the descriptor observed
  std::string name;
  int cell = 0;
  std::string_view unit;
  std::intmax_t scale_num = 1;
  std::intmax_t scale_den = 1;
  std::int32_t min = 0;
  std::int32_t max = 0;
  std::uint64_t reads = 0;
  std::uint64_t writes = 0;
  std::uint64_t overflows = 0;  // overflow records attributed to this variable
  // Doublings the largest observed magnitude can take before it leaves the 18-bit word.
  int headroom_bits() const;
};

enum class OpClass : std::uint8_t { load, store, add, multiply, divide, shift, complement, compare, jump, call, other };
std::string_view op_class_name(OpClass c);
OpClass op_class(isa::Op op);

// The 1819A instructions a routine's NEWFI code stands for, with their time from the ISA table.
class OpCounts {
 public:
  static constexpr std::size_t kInstructions = isa::table().size();

  void charge(const isa::Instruction& in, unsigned k) {
    const std::size_t i = index(in);
    ++counts_[i];
    micros_[i] += isa::reference_micros(in, k);
  }
  void add_call() { ++calls_; }

  std::uint64_t calls() const { return calls_; }
  std::uint64_t count(const isa::Instruction& in) const { return counts_[index(in)]; }
  std::uint64_t count(OpClass c) const;
  // Total time at the ISA table's reference cycle (isa::kReferenceCycleMicros).
  std::uint64_t reference_micros() const;

 private:
  static std::size_t index(const isa::Instruction& in) {
    return static_cast<std::size_t>(&in - isa::table().data());
  }
  std::array<std::uint64_t, kInstructions> counts_{};
  std::array<std::uint64_t, kInstructions> micros_{};
  std::uint64_t calls_ = 0;
};

namespace detail {
struct Access;
struct Empty {};
}  // namespace detail

class Context {
 public:
  // At most `max_overflows` records are kept; later ones are only counted.
  explicit Context(std::size_t max_overflows = 10000) : max_overflows_(max_overflows) {}
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  void set_frame(std::uint64_t frame) { frame_ = frame; }
  std::uint64_t frame() const { return frame_; }

  const std::vector<Overflow>& overflows() const { return overflows_; }
  std::uint64_t overflow_count() const { return overflows_.size() + dropped_; }
  const std::vector<Range>& ranges() const { return ranges_; }
  const Range* range(std::string_view name) const;

  struct RoutineCounts {
    std::string name;
    OpCounts counts;
  };
  // Operations outside any RoutineScope are counted under the name "(top level)".
  const std::deque<RoutineCounts>& routines() const { return routines_; }
  const OpCounts* counts(std::string_view routine) const;

  std::string overflow_report() const;
  std::string range_report() const;
  std::string count_report() const;

  // The context of this thread's innermost Scope, or null.
  static Context* current() { return current_; }

 private:
  friend class Scope;
  friend struct detail::Access;

  // Provenance of values with pending overflow records: a DAG of records and joins, so that a
  // record gets the name of the variable its value is finally stored to.
  struct Node {
    std::uint32_t record;  // index into overflows_, or kJoin
    std::uint32_t left;
    std::uint32_t right;
    std::uint32_t visited = 0;
  };
  static constexpr std::uint32_t kJoin = std::numeric_limits<std::uint32_t>::max();

  std::uint32_t record(Overflow o, std::uint32_t left, std::uint32_t right);
  std::uint32_t join(std::uint32_t left, std::uint32_t right);
  void attribute(std::uint32_t pending, const CellInfo& cell);
  static void update(Range& r, word::Word w, bool write);
  std::size_t range_index(const CellInfo& cell);
  Range& range_of(const CellInfo& cell) { return ranges_[range_index(cell)]; }
  OpCounts& routine_counts(const Routine* routine);

  static inline thread_local Context* current_ = nullptr;

  std::size_t max_overflows_;
  std::uint64_t frame_ = 0;
  std::vector<Overflow> overflows_;
  std::uint64_t dropped_ = 0;
  std::vector<Node> nodes_;
  std::uint32_t visit_epoch_ = 0;
  std::vector<Range> ranges_;
  std::unordered_map<const CellInfo*, std::size_t> range_index_;
  std::deque<RoutineCounts> routines_;  // stable addresses: counting_ points in
  std::unordered_map<const Routine*, std::size_t> routine_index_;
  const Routine* routine_ = nullptr;
  OpCounts* counting_ = nullptr;  // the counts of routine_, cached for the hot path
};

// Makes `context` this thread's current context until the scope ends (scopes nest).
class Scope {
 public:
  explicit Scope(Context& context) : previous_(Context::current_) { Context::current_ = &context; }
  ~Scope() { Context::current_ = previous_; }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  Context* previous_;
};

namespace detail {

// Where a variable found its range last time, so that the next observation skips the lookup.
struct RangeSlot {
  const Context* context = nullptr;
  std::uint32_t index = 0;
};

// The operations' way into the current context: inline fast paths, out-of-line slow ones.
struct Access {
  static Context& active();  // throws sharp::Error outside a Scope

  static void charge(const isa::Instruction& in, unsigned k = 0) {
    Context* c = Context::current_;
    if (c != nullptr && c->counting_ != nullptr) c->counting_->charge(in, k);
    else counts_for_charge().charge(in, k);
  }
  static std::uint32_t join(std::uint32_t left, std::uint32_t right) {
    return left == 0 || right == 0 ? left | right : active().join(left, right);
  }
  static void observe(const CellInfo& cell, word::Word w, bool write, RangeSlot& slot) {
    Context* c = Context::current_;
    if (c != nullptr && slot.context == c && slot.index < c->ranges_.size() && c->ranges_[slot.index].key == &cell)
      Context::update(c->ranges_[slot.index], w, write);
    else
      observe_slow(cell, w, write, slot);
  }
  static void attribute(std::uint32_t pending, const CellInfo& cell) {
    if (pending != 0) active().attribute(pending, cell);
  }
  static std::uint32_t overflowed(OnOverflow action, Overflow o, std::uint32_t left, std::uint32_t right);
  static const Routine* enter(const Routine& routine);
  static void leave(const Routine* previous);

 private:
  static OpCounts& counts_for_charge();
  static void observe_slow(const CellInfo& cell, word::Word w, bool write, RangeSlot& slot);
};

}  // namespace detail

// Counts the enclosed operations under `routine` (with one call's RJP/IJP linkage) for
// instrumented policies; nothing otherwise.
template <class P>
class RoutineScope {
 public:
  explicit RoutineScope(const Routine& routine) {
    if constexpr (P::instrumented) previous_ = detail::Access::enter(routine);
  }
  ~RoutineScope() {
    if constexpr (P::instrumented) detail::Access::leave(previous_);
  }
  RoutineScope(const RoutineScope&) = delete;
  RoutineScope& operator=(const RoutineScope&) = delete;

 private:
  [[no_unique_address]] std::conditional_t<P::instrumented, const Routine*, detail::Empty> previous_{};
};

}  // namespace sharp::fixed
