#include "asm/assembler.hpp"

#include <algorithm>
#include <cctype>
#include <functional>

#include <fmt/format.h>

#include "asm/directives.hpp"
#include "asm/fields.hpp"
#include "asm/source_files.hpp"
#include "isa/isa.hpp"

namespace sharp::assembler {
namespace {

std::string join_messages(const std::vector<SourceError>& diagnostics) {
  std::string text;
  for (const SourceError& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.what();
  }
  return text;
}

void check_machine(const isa::MachineConfig& m) {
  if (m.bank_words == 0 || m.bank_words > 010000)
    throw Error(fmt::format("bank size {} is outside 1..4096 words (the 12-bit y window)", m.bank_words));
  if (m.memory_words == 0 || m.memory_words > word::kWordMask + 1)
    throw Error(fmt::format("memory size {} is outside 1..262144 words (18-bit addresses)",
                            m.memory_words));
}

std::string expand_tabs(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\t') out.append(8 - out.size() % 8, ' ');
    else out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// What pass 1 decided about a line, for pass 2 and the listing.
struct Plan {
  enum class Kind : std::uint8_t { none, instruction, numeric, data, constant, reserve };
  Kind kind = Kind::none;
  const isa::Instruction* instruction = nullptr;
  std::uint32_t address = 0;
  std::uint32_t words = 0;
  std::vector<Expression> items;  // DATA and CON
  bool ok = true;
  // What the line declares about SR for the words below it; pass 2 follows these in source order.
  enum class SrEvent : std::uint8_t { none, reset, declare, unknown };
  SrEvent sr_event = SrEvent::none;
  std::optional<unsigned> sr_bank;  // declare: the data bank; none for SRBANK'P
};

std::optional<image::WordKind> word_kind(Plan::Kind k) {
  switch (k) {
    case Plan::Kind::constant: return image::WordKind::constant;
    case Plan::Kind::data:
    case Plan::Kind::reserve: return image::WordKind::data;
    default: return std::nullopt;
  }
}

image::SymbolKind label_kind(Plan::Kind k) {
  switch (k) {
    case Plan::Kind::constant: return image::SymbolKind::constant;
    case Plan::Kind::data:
    case Plan::Kind::reserve: return image::SymbolKind::data;
    default: return image::SymbolKind::code;
  }
}

struct SymbolEntry {
  Value value;
  std::uint32_t bits = 0;  // the value as the image records it
  image::SymbolKind kind = image::SymbolKind::code;
  SourcePos pos;
};

class SymbolTable : public SymbolLookup {
 public:
  const Value* find(std::string_view name) const override {
    const auto it = entries.find(name);
    return it == entries.end() ? nullptr : &it->second.value;
  }
  std::map<std::string, SymbolEntry, std::less<>> entries;
};

// Pass 1 evaluates ORG, BANK, SRBANK, RES and EQU as it reads them, so they see only the symbols above.
class SymbolsAbove : public SymbolLookup {
 public:
  explicit SymbolsAbove(const SymbolTable& table) : table_(table) {}
  const Value* find(std::string_view name) const override { return table_.find(name); }
  std::string undefined(std::string_view name) const override {
    return fmt::format("'{}' must be defined above this line (ORG, BANK, SRBANK, RES and EQU are "
                       "evaluated where they stand)",
                       name);
  }

 private:
  const SymbolTable& table_;
};

class Assembler {
 public:
  Assembler(const Options& options, SourceSet sources)
      : machine_(options.machine),
        lines_(std::move(sources.lines)),
        diagnostics_(std::move(sources.diagnostics)),
        plans_(lines_.size()) {}

  Assembly run() {
    for (std::size_t i = 0; i < lines_.size(); ++i) guarded(i, [&] { place(i); });
    end_file_section();
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      follow_sr(i);
      if (plans_[i].ok) guarded(i, [&] { encode(i); });
    }
    if (!diagnostics_.empty()) fail();
    std::vector<ListingLine> lines = listing();
    return {finish_image(), std::move(lines)};
  }

 private:
  // ---- diagnostics ----

  void report(std::size_t i, SourceError e) {
    plans_[i].ok = false;
    diagnostics_.push_back({i, std::move(e)});
  }

  void guarded(std::size_t i, const std::function<void()>& step) {
    try {
      step();
    } catch (const SourceError& e) {
      report(i, e);
    }
  }

  [[noreturn]] void fail() {
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
    std::vector<SourceError> errors;
    for (auto& d : diagnostics_) errors.push_back(std::move(d.error));
    throw AssemblyError(std::move(errors));
  }

  SourcePos at(std::size_t i, int column) const {
    return {lines_[i].pos.file, lines_[i].pos.line, column};
  }
  const SplitLine& fields(std::size_t i) const { return *lines_[i].fields; }

  // ---- pass 1: placement and symbols ----

  void place(std::size_t i) {
    if (lines_[i].file_instance != file_instance_) {
      end_file_section();
      file_instance_ = lines_[i].file_instance;
      plans_[i].sr_event = Plan::SrEvent::reset;
    }
    if (!lines_[i].fields) {  // the reader reported why
      plans_[i].ok = false;
      return;
    }
    const SplitLine& f = fields(i);
    if (!f.statement) return;
    const std::string& op = f.operation.text;
    if (std::isdigit(static_cast<unsigned char>(op.front()))) return place_words(i, Plan::Kind::numeric, 1);
    if (const DirectiveInfo* d = find_directive(op)) return place_directive(i, *d);
    plans_[i].instruction = isa::find(op);
    place_words(i, Plan::Kind::instruction, 1);  // an unknown operation still takes its word
    if (!plans_[i].instruction)
      report(i, SourceError(at(i, f.operation.column), fmt::format("unknown operation '{}'", op)));
  }

  void place_directive(std::size_t i, const DirectiveInfo& d) {
    const SplitLine& f = fields(i);
    if (d.directive == Directive::INCLUDE) return close_routine();  // read, and checked, by the reader
    if (d.directive == Directive::SRBANK) plans_[i].sr_event = Plan::SrEvent::unknown;  // until it checks
    if (d.directive == Directive::ROUTINE || d.directive == Directive::ORG || d.directive == Directive::BANK)
      plans_[i].sr_event = Plan::SrEvent::reset;
    if (d.directive == Directive::EQU) {
      if (!f.label.present()) throw SourceError(at(i, f.operation.column), "EQU needs a label: NAME EQU'VALUE");
    } else if (f.label.present() && !takes_label(d.directive)) {
      throw SourceError(at(i, 1), fmt::format("{} takes no label", d.name));
    }
    if (d.directive == Directive::ROUTINE) return start_routine_pending(i);
    if (!f.operand.present())
      throw SourceError(at(i, f.operation.column), fmt::format("{} needs an operand: {}", d.name, d.form));
    switch (d.directive) {
      case Directive::ORG: return origin(i);
      case Directive::BANK: return bank(i);
      case Directive::SRBANK: return sr_bank(i);
      case Directive::EQU: return equate(i);
      case Directive::DATA:
      case Directive::CON: return word_list(i, d.directive == Directive::DATA ? Plan::Kind::data : Plan::Kind::constant);
      case Directive::RES: return reserve(i);
      default: return;
    }
  }

  // A list that does not parse still takes a word per item, so the addresses after it stay right.
  void word_list(std::size_t i, Plan::Kind kind) {
    const Field& operand = fields(i).operand;
    try {
      plans_[i].items = parse_expression_list(operand, at(i, 0));
    } catch (const SourceError&) {
      place_words(i, kind, static_cast<std::uint32_t>(std::count(operand.text.begin(), operand.text.end(), ',') + 1));
      throw;
    }
    place_words(i, kind, static_cast<std::uint32_t>(plans_[i].items.size()));
  }

  static bool takes_label(Directive d) {
    return d == Directive::DATA || d == Directive::CON || d == Directive::RES;
  }

  std::pair<Expression, Value> evaluate_above(std::size_t i) const {
    Expression e = parse_expression(fields(i).operand, at(i, 0));
    const Value v = evaluate(e, location_, SymbolsAbove(symbols_), at(i, 0));
    return {std::move(e), v};
  }

  void origin(std::size_t i) {
    const auto [e, v] = evaluate_above(i);
    const std::uint32_t offset =
        v.address ? memory_field(v, bank_, machine_, e, at(i, 0))
                  : static_cast<std::uint32_t>(number_in(v, e, i, machine_.bank_words - 1, "ORG offset"));
    close_routine();
    location_ = bank_ * machine_.bank_words + offset;
  }

  void bank(std::size_t i) {
    const auto [e, v] = evaluate_above(i);
    bank_ = static_cast<std::uint32_t>(number_in(v, e, i, machine_.banks() - 1, "the bank"));
    close_routine();
    location_ = bank_ * machine_.bank_words;
  }

  // SRBANK'N or SRBANK'P. SR can number 16 banks (isa::sr_bank), and only those the machine has.
  void sr_bank(std::size_t i) {
    Plan& plan = plans_[i];
    if (fields(i).operand.text == kSrOff) {
      plan.sr_bank.reset();
    } else {
      const auto [e, v] = evaluate_above(i);
      const std::uint32_t max = std::min(machine_.banks(), std::uint32_t{isa::kSrBanks}) - 1;
      plan.sr_bank = static_cast<unsigned>(number_in(v, e, i, max, "the SR data bank"));
    }
    plan.sr_event = Plan::SrEvent::declare;
  }

  void equate(std::size_t i) {
    const auto [e, v] = evaluate_above(i);
    define(i, v, word_field(v, e, at(i, 0)), image::SymbolKind::equate);
  }

  void reserve(std::size_t i) {
    const auto [e, v] = evaluate_above(i);
    const auto n = number_in(v, e, i, machine_.bank_words, "the RES count");
    if (n == 0) throw SourceError(at(i, e.column), "RES reserves at least one word");
    place_words(i, Plan::Kind::reserve, static_cast<std::uint32_t>(n));
  }

  std::int64_t number_in(const Value& v, const Expression& e, std::size_t i, std::uint32_t max,
                         std::string_view what) const {
    if (v.address) throw SourceError(at(i, e.column), fmt::format("{} must be a number, not an address", what));
    if (v.minus_zero || v.number < 0 || v.number > max)
      throw SourceError(at(i, e.column),
                        fmt::format("{} {} is outside 0..{} (0{:o})", what, e.text, max, max));
    return v.number;
  }

  void place_words(std::size_t i, Plan::Kind kind, std::uint32_t count) {
    Plan& plan = plans_[i];
    plan.kind = kind;
    plan.address = location_;
    plan.words = count;
    const std::uint32_t first = location_;
    location_ += count;
    if (fields(i).label.present())
      guarded(i, [&] { define(i, {first, true, false, false}, first, label_kind(kind)); });
    if (!in_bank(first, count)) {
      const std::uint32_t end = (bank_ + 1) * machine_.bank_words;
      return report(i, SourceError(at(i, fields(i).operation.column),
                                   fmt::format("the word at 0{:o} runs past the end of bank {} "
                                               "(0{:o}); start a new BANK",
                                               std::max(first, end), bank_, end - 1)));
    }
    occupy(i, first, count);
    track_routine(i, first, count);
  }

  bool in_bank(std::uint32_t first, std::uint32_t count) const {
    const std::uint64_t end = std::uint64_t{bank_ + 1} * machine_.bank_words;
    return first >= bank_ * machine_.bank_words && std::uint64_t{first} + count <= end &&
           std::uint64_t{first} + count <= machine_.memory_words;
  }

  void occupy(std::size_t i, std::uint32_t first, std::uint32_t count) {
    for (std::uint32_t a = first; a < first + count; ++a) {
      const auto [it, fresh] = occupied_.emplace(a, i);
      if (!fresh) {
        const SourcePos& other = lines_[it->second].pos;
        return report(i, SourceError(at(i, fields(i).operation.column),
                                     fmt::format("address 0{:o} already holds a word from {}:{}", a,
                                                 other.file, other.line)));
      }
    }
  }

  void define(std::size_t i, const Value& v, std::uint32_t bits, image::SymbolKind kind) {
    const std::string& name = fields(i).label.text;
    const auto [it, fresh] = symbols_.entries.emplace(name, SymbolEntry{v, bits, kind, at(i, 1)});
    if (!fresh)
      throw SourceError(at(i, 1), fmt::format("duplicate symbol '{}' (first defined at {})", name,
                                              it->second.pos.str()));
  }

  // ---- routines ----

  void start_routine_pending(std::size_t i) {
    if (fields(i).operand.present())
      throw SourceError(at(i, fields(i).operand.column), "ROUTINE takes no operand");
    if (pending_routine_)
      throw SourceError(at(i, fields(i).operation.column),
                        fmt::format("ROUTINE follows the ROUTINE of line {} with no word between",
                                    lines_[*pending_routine_].pos.line));
    close_routine();
    pending_routine_ = i;
  }

  void track_routine(std::size_t i, std::uint32_t first, std::uint32_t count) {
    if (pending_routine_) {
      pending_routine_.reset();
      if (!fields(i).label.present())
        return report(i, SourceError(at(i, fields(i).operation.column),
                                     "a routine's entry word needs a label naming the routine"));
      routine_ = image::Routine{fields(i).label.text, first, first, 0, 0, 0};
    }
    if (!routine_) return;
    routine_->last = first + count - 1;
  }

  void close_routine() {
    if (routine_) routines_.push_back(std::move(*routine_));
    routine_.reset();
  }

  void end_file_section() {
    close_routine();
    if (!pending_routine_) return;
    const std::size_t i = *pending_routine_;
    pending_routine_.reset();
    report(i, SourceError(at(i, fields(i).operation.column), "ROUTINE is not followed by a word in its file"));
  }

  // ---- pass 2: the SR declarations (docs/assembler.md, "Routines in another bank") ----

  void follow_sr(std::size_t i) {
    const Plan& plan = plans_[i];
    switch (plan.sr_event) {
      case Plan::SrEvent::none: return;
      case Plan::SrEvent::reset: sr_ = {}; return;
      case Plan::SrEvent::unknown: sr_.unknown = true; return;
      case Plan::SrEvent::declare: {
        // Declaring what SR already is needs no new ENTSR.
        const bool already = !sr_.unknown && sr_.set && sr_.bank == plan.sr_bank;
        sr_ = {plan.sr_bank, i, already, false};
        return;
      }
    }
  }

  static std::string sr_operand(const std::optional<unsigned>& bank) {
    return bank ? std::to_string(*bank) : std::string(kSrOff);
  }
  static std::string data_bank_text(const std::optional<unsigned>& bank) {
    return bank ? fmt::format("data bank {}", *bank) : std::string("SR off");
  }
  std::string line_text(std::size_t i) const { return fmt::format("{}:{}", lines_[i].pos.file, lines_[i].pos.line); }

  // "SRBANK'1 at main.s:3 declares data bank 1", or the SR-off start of a section.
  std::string declaration_text() const {
    if (!sr_.declared_at) return "SR is off here (every file, BANK, ORG and ROUTINE starts with SR off)";
    return fmt::format("SRBANK'{} at {} declares {}", sr_operand(sr_.bank), line_text(*sr_.declared_at),
                       data_bank_text(sr_.bank));
  }

  // The bank a memory operand must be in: the declared SR bank for a data instruction, else the
  // bank of P; and the reason, for the out-of-window message.
  std::uint32_t operand_bank(std::size_t i, const isa::Instruction& in, const Value& v) const {
    if (in.bank == isa::Bank::data && sr_.unknown && v.address && v.number >= 0)  // after a faulty SRBANK
      return static_cast<std::uint32_t>(v.number / machine_.bank_words);        // no guess to check against
    return data_in_sr_bank(in) ? *sr_.bank : bank_of(i);
  }
  std::string operand_bank_reason(const isa::Instruction& in) const {
    return data_in_sr_bank(in) ? fmt::format("its data bank, as {}", declaration_text()) : std::string();
  }
  bool data_in_sr_bank(const isa::Instruction& in) const {
    return in.bank == isa::Bank::data && !sr_.unknown && sr_.bank.has_value();
  }

  static bool sets_sr(const isa::Instruction& in) { return in.op == isa::Op::ENTSR || in.op == isa::Op::STRSR; }

  // The code must make the declaration true before it relies on it, and keep SR off across calls.
  void check_sr(std::size_t i, const isa::Instruction& in, std::uint32_t field) const {
    if (sr_.unknown) return;
    const SplitLine& f = fields(i);
    const std::string statement = f.operand.present() ? f.operation.text + "'" + f.operand.text : f.operation.text;
    if (sets_sr(in)) {
      const std::optional<unsigned> selected =
          in.op == isa::Op::ENTSR ? isa::sr_data_bank(field) : std::optional<unsigned>();
      if (selected != sr_.bank)
        throw SourceError(at(i, f.operation.column),
                          fmt::format("{} {}, but {}; write SRBANK'{} above it", statement,
                                      selected ? fmt::format("selects data bank {}", *selected) : "turns SR off",
                                      declaration_text(), sr_operand(selected)));
      return;
    }
    if (in.bank == isa::Bank::data && in.operand == isa::Operand::memory && !sr_.set)
      throw SourceError(at(i, f.operation.column),
                        fmt::format("{} addresses {} as {}, but no {} comes between that line and this one",
                                    f.operation.text, sr_.bank ? data_bank_text(sr_.bank) : "the bank of P",
                                    declaration_text(), sr_setting_text()));
    if (isa::is_linkage(in.op) && (sr_.bank || !sr_.set))
      throw SourceError(at(i, f.operation.column),
                        fmt::format("{} is a call or return, but {}{}: routines are entered and left with "
                                    "SR off; turn it off above this line (SRBANK'{}, then STRSR or ENTSR'0)",
                                    f.operation.text, declaration_text(),
                                    sr_.set ? "" : fmt::format(" and no {} has come since", sr_setting_text()),
                                    kSrOff));
  }

  // The instruction that makes the current declaration true.
  std::string sr_setting_text() const {
    if (sr_.bank) return fmt::format("ENTSR'0{:o}", isa::sr_selecting(*sr_.bank));
    return "STRSR or ENTSR with SR bit 3 clear";
  }

  // ---- pass 2: encoding ----

  void encode(std::size_t i) {
    const Plan& plan = plans_[i];
    switch (plan.kind) {
      case Plan::Kind::none: return;
      case Plan::Kind::instruction: return encode_instruction(i);
      case Plan::Kind::numeric: return encode_numeric(i);
      case Plan::Kind::data:
      case Plan::Kind::constant:
        for (std::uint32_t k = 0; k < plan.words; ++k) {
          const Expression& e = plan.items[k];
          const Value v = evaluate(e, plan.address + k, symbols_, at(i, 0));
          emit(i, plan.address + k, word_field(v, e, at(i, 0)), e.column);
        }
        return;
      case Plan::Kind::reserve:
        for (std::uint32_t k = 0; k < plan.words; ++k)
          emit(i, plan.address + k, 0, fields(i).operation.column);
        return;
    }
  }

  std::pair<Expression, Value> operand(std::size_t i) const {
    Expression e = parse_expression(fields(i).operand, at(i, 0));
    const Value v = evaluate(e, plans_[i].address, symbols_, at(i, 0));
    return {std::move(e), v};
  }

  void encode_instruction(std::size_t i) {
    const isa::Instruction& in = *plans_[i].instruction;
    try {
      const std::uint32_t field = operand_field(i, in);
      check_sr(i, in, field);
      emit(i, plans_[i].address, isa::encode(in, field).bits(), fields(i).operation.column);
    } catch (const SourceError&) {
      if (sets_sr(in)) sr_.set = true;  // a faulty ENTSR is one fault, not one per data word below it
      throw;
    }
    if (sets_sr(in)) sr_.set = true;
  }

  std::uint32_t operand_field(std::size_t i, const isa::Instruction& in) const {
    const SplitLine& f = fields(i);
    if (in.operand == isa::Operand::none) {
      if (f.operand.present())
        throw SourceError(at(i, f.operand.column), fmt::format("{} takes no operand", in.mnemonic));
      return 0;
    }
    if (!f.operand.present())
      throw SourceError(at(i, f.operation.column),
                        fmt::format("{} needs {}: {}'{}", in.mnemonic, operand_noun(in.operand),
                                    in.mnemonic, operand_placeholder(in.operand)));
    const auto [e, v] = operand(i);
    switch (in.operand) {
      case isa::Operand::memory:
        return memory_field(v, operand_bank(i, in, v), machine_, e, at(i, 0), operand_bank_reason(in));
      case isa::Operand::constant: return constant_field(v, e, at(i, 0));
      default: return count_field(v, e, at(i, 0));
    }
  }

  static std::string_view operand_noun(isa::Operand o) {
    switch (o) {
      case isa::Operand::memory: return "an address";
      case isa::Operand::constant: return "a constant";
      default: return "a count";
    }
  }
  static std::string_view operand_placeholder(isa::Operand o) {
    switch (o) {
      case isa::Operand::memory: return "ADDRESS";
      case isa::Operand::constant: return "CONSTANT";
      default: return "COUNT";
    }
  }

  void encode_numeric(std::size_t i) {
    const SplitLine& f = fields(i);
    if (!f.operand.present())
      throw SourceError(at(i, f.operation.column),
                        fmt::format("a numeric word is written F'Y, e.g. 0'0, not '{}'", f.operation.text));
    const Expression fe = parse_expression(f.operation, at(i, 0));
    const std::uint32_t function = function_field(evaluate(fe, plans_[i].address, symbols_, at(i, 0)), fe, at(i, 0));
    const auto [e, v] = operand(i);
    const std::uint32_t y = raw_field(v, bank_of(i), machine_, e, at(i, 0));
    emit(i, plans_[i].address, (function << 12) | y, f.operation.column);
  }

  std::uint32_t bank_of(std::size_t i) const { return plans_[i].address / machine_.bank_words; }

  void emit(std::size_t i, std::uint32_t address, std::uint32_t bits, int column) {
    image_.words[address] = word::Word::from_bits(bits);
    if (const auto k = word_kind(plans_[i].kind)) image_.kinds[address] = *k;
    image_.source[address] = at(i, column);
  }

  // ---- results ----

  image::Image finish_image() {
    for (const auto& [name, entry] : symbols_.entries)
      image_.symbols.push_back({name, entry.bits, entry.kind});
    std::sort(routines_.begin(), routines_.end(),
              [](const image::Routine& a, const image::Routine& b) { return a.entry < b.entry; });
    for (image::Routine& r : routines_) {
      const image::WordCounts n = image_.count_words(r.entry, r.last);
      r.code_words = n.code;
      r.constant_words = n.constant;
      r.data_words = n.data;
    }
    image_.routines = std::move(routines_);
    return std::move(image_);
  }

  std::vector<ListingLine> listing() const {
    std::vector<ListingLine> out;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const Plan& plan = plans_[i];
      std::string text = expand_tabs(lines_[i].text);
      if (plan.kind == Plan::Kind::none) {
        out.push_back({std::nullopt, std::nullopt, std::move(text)});
      } else if (plan.kind == Plan::Kind::reserve) {
        out.push_back({plan.address, std::nullopt, std::move(text)});
      } else {
        for (std::uint32_t k = 0; k < plan.words; ++k)
          out.push_back({plan.address + k, image_.words.at(plan.address + k), k == 0 ? std::move(text) : ""});
      }
    }
    return out;
  }

  const isa::MachineConfig& machine_;
  std::vector<SourceLine> lines_;
  std::vector<Diagnostic> diagnostics_;
  std::vector<Plan> plans_;
  SymbolTable symbols_;
  std::map<std::uint32_t, std::size_t> occupied_;  // address -> line that placed it
  std::uint32_t bank_ = 0;
  std::uint32_t location_ = 0;
  int file_instance_ = -1;
  std::optional<std::size_t> pending_routine_;  // a ROUTINE line waiting for its entry word
  std::optional<image::Routine> routine_;       // the routine being placed
  // What the source has declared about SR at the line pass 2 is encoding.
  struct SrState {
    std::optional<unsigned> bank;            // the declared data bank; none: SR off
    std::optional<std::size_t> declared_at;  // the SRBANK line; none: the SR-off start of a section
    bool set = true;       // an ENTSR or STRSR that makes the declaration true has come since
    bool unknown = false;  // after a faulty SRBANK nothing is checked until the next declaration
  };
  SrState sr_;
  std::vector<image::Routine> routines_;
  image::Image image_;
};

}  // namespace

AssemblyError::AssemblyError(std::vector<SourceError> diagnostics)
    : Error(join_messages(diagnostics)), diagnostics_(std::move(diagnostics)) {}

Assembly assemble(const std::vector<std::filesystem::path>& files, const Options& options) {
  check_machine(options.machine);
  SourceSet sources = read_sources(files, {options.include_dirs, &options.memory_files});
  return Assembler(options, std::move(sources)).run();
}

}  // namespace sharp::assembler
