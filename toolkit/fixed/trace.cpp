#include "fixed/trace.hpp"

#include "fixed/cost.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>

#include <fmt/format.h>

namespace sharp::fixed {

namespace {

std::string_view base_name(const char* path) {
  const std::string_view p(path);
  const auto slash = p.find_last_of('/');
  return slash == std::string_view::npos ? p : p.substr(slash + 1);
}

std::string operand_text(const Operand& o) {
  return fmt::format("{} ({:0{}o})", o.value, o.bits, o.wide ? 12 : 6);
}

std::string scale_text(std::intmax_t num, std::intmax_t den) {
  return den == 1 ? fmt::format("{}", num) : fmt::format("{}/{}", num, den);
}

double physical(std::int64_t counts, std::intmax_t num, std::intmax_t den) {
  return static_cast<double>(counts) * static_cast<double>(den) / static_cast<double>(num);
}

}  // namespace

std::string_view operation_name(Operation op) {
  switch (op) {
    case Operation::add: return "add";
    case Operation::subtract: return "subtract";
    case Operation::divide: return "divide";
    case Operation::divide_by_zero: return "divide by zero";
    case Operation::shift_left: return "shift left";
    case Operation::narrow: return "narrow";
    case Operation::round: return "round";
  }
  return "?";
}

std::string Overflow::describe() const {
  std::string what = binary ? fmt::format("{} {}, {}", operation_name(operation), operand_text(lhs),
                                          operand_text(rhs))
                            : fmt::format("{} {}", operation_name(operation), operand_text(lhs));
  const bool to_word = !result.wide || operation == Operation::divide || operation == Operation::divide_by_zero;
  return fmt::format("{}:{}: {}: {} leaves the {}; machine result {} (frame {}{}{})",
                     base_name(where.file_name()), where.line(), variable.empty() ? "(not stored)" : variable,
                     what, to_word ? "18-bit word" : "36-bit accumulator", operand_text(result), frame,
                     routine.empty() ? "" : ", in ", routine);
}

int Range::headroom_bits() const {
  const auto largest = static_cast<std::uint32_t>(std::max(std::abs(min), std::abs(max)));
  return word::kWordBits - 1 - std::bit_width(largest);
}

std::string_view op_class_name(OpClass c) {
  switch (c) {
    case OpClass::load: return "loads";
    case OpClass::store: return "stores";
    case OpClass::add: return "adds";
    case OpClass::multiply: return "multiplies";
    case OpClass::divide: return "divides";
    case OpClass::shift: return "shifts";
    case OpClass::complement: return "complements";
    case OpClass::compare: return "compares";
    case OpClass::jump: return "jumps";
    case OpClass::call: return "linkage";
    case OpClass::other: return "other";
  }
  return "?";
}

OpClass op_class(isa::Op op) {
  using enum isa::Op;
  switch (op) {
    case ENTAU: case ENTAL: case ENTALK: case ENTB: case ENTBK: return OpClass::load;
    case STRZ: case STRB: case STRAL: case STRAU: return OpClass::store;
    case ADDAL: case SUBAL: case ADDA: case SUBA: case ADDALK: case ENTBKB: return OpClass::add;
    case MULAL: return OpClass::multiply;
    case DIVA: return OpClass::divide;
    case RSHAU: case RSHAL: case RSHA: case LSHAU: case LSHAL: case LSHA: case SF: return OpClass::shift;
    case CPAL: case CPAU: case CPA: return OpClass::complement;
    case CMAL: case CMSK: return OpClass::compare;
    case JP: case JPAUZ: case JPALZ: case JPAUNZ: case JPALNZ: case JPAUP: case JPALP: case JPAUNG:
    case JPALNG: case BJP: return OpClass::jump;
    case RJP: case IJP: case IRJP: return OpClass::call;
    default: return OpClass::other;
  }
}

std::uint64_t OpCounts::count(OpClass c) const {
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < kInstructions; ++i)
    if (op_class(isa::table()[i].op) == c) n += counts_[i];
  return n;
}

std::uint64_t OpCounts::reference_micros() const {
  std::uint64_t total = 0;
  for (auto m : micros_) total += m;
  return total;
}

const Range* Context::range(std::string_view name) const {
  const auto it = std::find_if(ranges_.begin(), ranges_.end(), [&](const Range& r) { return r.name == name; });
  return it == ranges_.end() ? nullptr : &*it;
}

const OpCounts* Context::counts(std::string_view routine) const {
  const auto it = std::find_if(routines_.begin(), routines_.end(),
                               [&](const RoutineCounts& r) { return r.name == routine; });
  return it == routines_.end() ? nullptr : &it->counts;
}

std::uint32_t Context::record(Overflow o, std::uint32_t left, std::uint32_t right) {
  if (overflows_.size() >= max_overflows_) {
    ++dropped_;
    return join(left, right);
  }
  overflows_.push_back(std::move(o));
  nodes_.push_back({static_cast<std::uint32_t>(overflows_.size() - 1), left, right});
  return static_cast<std::uint32_t>(nodes_.size());
}

std::uint32_t Context::join(std::uint32_t left, std::uint32_t right) {
  if (left == 0 || left == right) return right;
  if (right == 0) return left;
  nodes_.push_back({kJoin, left, right});
  return static_cast<std::uint32_t>(nodes_.size());
}

// Names every record reachable from `pending` that has no name yet. A named record's ancestors were
// named with it, so the walk stops there.
void Context::attribute(std::uint32_t pending, const CellInfo& cell) {
  ++visit_epoch_;
  std::vector<std::uint32_t> stack{pending};
  while (!stack.empty()) {
    const std::uint32_t id = stack.back();
    stack.pop_back();
    if (id == 0 || id > nodes_.size()) continue;
    Node& n = nodes_[id - 1];
    if (n.visited == visit_epoch_) continue;
    n.visited = visit_epoch_;
    if (n.record != kJoin) {
      Overflow& o = overflows_[n.record];
      if (!o.variable.empty()) continue;
      o.variable = std::string(cell.name);
      ++range_of(cell).overflows;
    }
    stack.push_back(n.left);
    stack.push_back(n.right);
  }
}

std::size_t Context::range_index(const CellInfo& cell) {
  const auto [it, added] = range_index_.try_emplace(&cell, ranges_.size());
  if (added) {
    Range r;
    r.key = &cell;
    r.name = std::string(cell.name);
    r.cell = cell.number;
    r.unit = cell.unit;
    r.scale_num = cell.scale_num;
    r.scale_den = cell.scale_den;
    ranges_.push_back(std::move(r));
  }
  return it->second;
}

void Context::update(Range& r, word::Word w, bool write) {
  const std::int32_t v = w.value();
  if (r.reads + r.writes == 0) {
    r.min = r.max = v;
  } else {
    r.min = std::min(r.min, v);
    r.max = std::max(r.max, v);
  }
  ++(write ? r.writes : r.reads);
}

OpCounts& Context::routine_counts(const Routine* routine) {
  const auto [it, added] = routine_index_.try_emplace(routine, routines_.size());
  if (added) routines_.push_back({routine ? std::string(routine->name) : "(top level)", {}});
  return routines_[it->second].counts;
}

std::string Context::overflow_report() const {
  std::string out;
  for (const Overflow& o : overflows_) out += o.describe() + "\n";
  if (dropped_ > 0) out += fmt::format("... and {} more overflows (not kept)\n", dropped_);
  if (out.empty()) out = "no overflows\n";
  return out;
}

std::string Context::range_report() const {
  std::string out = fmt::format("{:<8} {:>5} {:>9} {:<8} {:>8} {:>8} {:>12} {:>12} {:>8} {:>9}\n", "variable",
                                "cell", "scale", "unit", "min", "max", "min (unit)", "max (unit)", "headroom",
                                "overflows");
  for (const Range& r : ranges_) {
    if (r.reads + r.writes == 0) {
      out += fmt::format("{:<8} {:>5} {:>9} {:<8} {:>8} {:>8} {:>12} {:>12} {:>8} {:>9}\n", r.name, r.cell,
                         scale_text(r.scale_num, r.scale_den), r.unit, "-", "-", "-", "-", "-", r.overflows);
      continue;
    }
    out += fmt::format("{:<8} {:>5} {:>9} {:<8} {:>8} {:>8} {:>12.5g} {:>12.5g} {:>8} {:>9}\n", r.name, r.cell,
                       scale_text(r.scale_num, r.scale_den), r.unit, r.min, r.max,
                       physical(r.min, r.scale_num, r.scale_den), physical(r.max, r.scale_num, r.scale_den),
                       r.headroom_bits(), r.overflows);
  }
  return out;
}

std::string Context::count_report() const {
  std::string out;
  for (const RoutineCounts& r : routines_) {
    const OpCounts& c = r.counts;
    const std::uint64_t calls = std::max<std::uint64_t>(c.calls(), 1);
    out += fmt::format("{}: {} call(s), {} us at the {} us reference cycle ({:.1f} us per call)\n", r.name,
                       c.calls(), c.reference_micros(), isa::kReferenceCycleMicros,
                       static_cast<double>(c.reference_micros()) / static_cast<double>(calls));
    std::string classes, instructions;
    for (auto cls : {OpClass::load, OpClass::store, OpClass::add, OpClass::multiply, OpClass::divide,
                     OpClass::shift, OpClass::complement, OpClass::compare, OpClass::jump, OpClass::call,
                     OpClass::other})
      if (const auto n = c.count(cls)) classes += fmt::format(" {} {}", op_class_name(cls), n);
    for (const isa::Instruction& in : isa::table())
      if (const auto n = c.count(in)) instructions += fmt::format(" {}x{}", in.mnemonic, n);
    out += "  " + classes.substr(1) + "\n  " + instructions.substr(instructions.empty() ? 0 : 1) + "\n";
  }
  return out;
}

namespace detail {

Context& Access::active() {
  if (Context::current_ == nullptr)
    throw Error("NEWFI: an instrumented operation ran with no trace context (create a fixed::Scope)");
  return *Context::current_;
}

OpCounts& Access::counts_for_charge() {
  Context& c = active();
  if (c.counting_ == nullptr) c.counting_ = &c.routine_counts(c.routine_);
  return *c.counting_;
}

void Access::observe_slow(const CellInfo& cell, word::Word w, bool write, RangeSlot& slot) {
  Context& c = active();
  slot.context = &c;
  slot.index = static_cast<std::uint32_t>(c.range_index(cell));
  Context::update(c.ranges_[slot.index], w, write);
}

std::uint32_t Access::overflowed(OnOverflow action, Overflow o, std::uint32_t left, std::uint32_t right) {
  Context* c = Context::current_;
  if (c != nullptr) {
    o.frame = c->frame_;
    if (c->routine_ != nullptr) o.routine = std::string(c->routine_->name);
  }
  if (action == OnOverflow::trap) {
    if (c != nullptr) c->record(o, 0, 0);
    throw OverflowTrap(std::move(o));
  }
  return active().record(std::move(o), left, right);
}

const Routine* Access::enter(const Routine& routine) {
  Context& c = active();
  const Routine* previous = c.routine_;
  c.routine_ = &routine;
  c.counting_ = &c.routine_counts(&routine);
  c.counting_->add_call();
  c.counting_->charge(op::RJP, 0);
  c.counting_->charge(op::IJP, 0);
  return previous;
}

void Access::leave(const Routine* previous) {
  Context& c = active();
  c.routine_ = previous;
  c.counting_ = nullptr;
}

}  // namespace detail

}  // namespace sharp::fixed
