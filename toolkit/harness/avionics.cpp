#include "harness/avionics.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>
#include <set>

#include <fmt/format.h>

#include "asm/assembler.hpp"
#include "common/common_block.hpp"
#include "support/error.hpp"

namespace sharp::harness {

namespace {

constexpr std::size_t kMaxRecords = 10000;  // kept per configuration; the rest are counted

std::vector<int> expand(const std::vector<CellRange>& ranges) {
  std::vector<int> out;
  for (const CellRange& r : ranges)
    for (int i = 0; i < r.count; ++i) out.push_back(r.first + i);
  return out;
}

std::vector<int> unique_sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::string source_line(const image::Image& image, std::uint32_t address) {
  const auto it = image.source.find(address);
  if (it == image.source.end()) return fmt::format("{:06o}", address);
  return fmt::format("{}:{}", it->second.file, it->second.line);
}

}  // namespace

void TimeStats::add(double us, std::uint64_t frame) {
  ++calls;
  min_us = std::min(min_us, us);
  if (us > max_us || calls == 1) {
    max_us = us;
    worst_frame = frame;
  }
  sum_us += us;
}

namespace {

// What an assembled program depends on: the same sources on the same machine, over the same cell
// addresses, give the same program.
struct AssemblyKey {
  isa::MachineConfig machine;
  std::vector<Source> listing_sources;
  std::vector<Source> includes;
  std::vector<std::uint32_t> address;
  bool operator==(const AssemblyKey&) const = default;
};

std::vector<std::uint32_t> cell_addresses(const common::CommonBlock& block) {
  std::vector<std::uint32_t> address(block.size() + 1, 0);
  for (const common::CellSpec& spec : block.cells())
    for (int i = 0; i < spec.count; ++i)
      address[static_cast<std::size_t>(spec.cell + i)] = spec.address + static_cast<std::uint32_t>(i);
  return address;
}

std::shared_ptr<const EmulatedProgram> assemble_uncached(const AssemblyKey& key) {
  assembler::Options options;
  options.machine = key.machine;
  std::vector<std::filesystem::path> files;
  for (const Source& s : key.listing_sources) {
    options.memory_files[s.name] = s.text;
    files.emplace_back(s.name);
  }
  for (const Source& s : key.includes) options.memory_files[s.name] = s.text;
  auto result = std::make_shared<EmulatedProgram>();
  result->machine = key.machine;
  result->image = assembler::assemble(files, options).image;
  result->address = key.address;
  return result;
}

}  // namespace

// Assembling the whole program takes milliseconds, a third of a 30 s flight's cost in the emulator,
// and campaigns and benchmarks fly the same program again and again: the last few are kept.
std::shared_ptr<const EmulatedProgram> assemble(const Program& program, const isa::MachineConfig& machine) {
  constexpr std::size_t kKept = 4;
  static std::mutex mutex;
  static std::deque<std::pair<AssemblyKey, std::shared_ptr<const EmulatedProgram>>> kept;
  AssemblyKey key{machine, program.listing_sources, program.includes, cell_addresses(*program.block)};
  {
    const std::lock_guard lock(mutex);
    for (const auto& [k, p] : kept)
      if (k == key) return p;
  }
  std::shared_ptr<const EmulatedProgram> assembled = assemble_uncached(key);  // throws before it is kept
  const std::lock_guard lock(mutex);
  kept.emplace_front(std::move(key), assembled);
  if (kept.size() > kKept) kept.pop_back();
  return assembled;
}

Avionics::Avionics(const Program& program, Configuration configuration, std::shared_ptr<const EmulatedProgram> emulated,
                   Tracing tracing)
    : program_(program),
      block_(*program.block),
      configuration_(std::move(configuration)),
      emulated_(std::move(emulated)),
      tracing_(tracing) {
  for (const auto& [name, form] : configuration_.forms) program_.routine(name);  // names a routine
  for (std::string_view name : program_.frame) {
    const RoutineSpec& r = program_.routine(name);
    Slot s;
    s.routine = &r;
    s.form = configuration_.form_of(r.name);
    if (!r.has(s.form))
      throw Error(fmt::format("configuration {}: routine {} has no {} form", configuration_.name, r.name,
                              form_name(s.form)));
    std::vector<int> all = expand(r.inputs);
    std::vector<int> written = expand(r.outputs);
    const std::vector<int> state = expand(r.state);
    written.insert(written.end(), state.begin(), state.end());
    all.insert(all.end(), written.begin(), written.end());
    s.cells = unique_sorted(std::move(all));
    s.written = unique_sorted(std::move(written));
    slots_.push_back(std::move(s));
  }
  const auto all_in = [&](Form f) {
    return std::all_of(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.form == f; });
  };
  float_master_ = all_in(Form::floating);
  emulator_master_ = all_in(Form::emulated) && !program_.executive.empty();
  floats_.assign(block_.size(), 0.0);
  if (!float_master_ && !emulator_master_) words_.assign(block_.size(), word::Word{});
  if (uses(Form::emulated)) {
    if (!emulated_) throw Error("configuration " + configuration_.name + " runs 1819A routines: no program assembled");
    machine_ = std::make_unique<emu::Machine>(emulated_->machine);
    machine_->load(emulated_->image);
    machine_->set_profiling(true);
    const auto entry_of = [&](std::string_view label) { return machine_->address_of(label); };
    if (emulator_master_) executive_entry_ = entry_of(program_.executive);
    for (Slot& s : slots_) {
      if (s.form != Form::emulated) continue;
      s.entry = entry_of(s.routine->entry_label());
      for (int c : s.cells) s.copy_in.push_back({c, address_of(c)});
      for (int c : s.written) s.copy_out.push_back({c, address_of(c)});
    }
  }
}

Avionics::~Avionics() = default;

bool Avionics::uses(Form form) const {
  return std::any_of(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.form == form; });
}

bool Avionics::has_times() const { return uses(Form::emulated) || (uses(Form::fixed) && tracing_ == Tracing::record); }

std::uint32_t Avionics::address_of(int cell) const {
  const std::uint32_t a = emulated_->address.at(static_cast<std::size_t>(cell));
  if (a == 0) throw Error(fmt::format("cell {} has no 1819A address", cell));
  return a;
}

void Avionics::record(OverflowRecord r) {
  if (records_.size() < kMaxRecords) records_.push_back(std::move(r));
  else ++dropped_records_;
}

void Avionics::set(int cell, double physical) {
  const auto index = static_cast<std::size_t>(cell) - 1;
  if (float_master_) {
    floats_.at(index) = physical;
    return;
  }
  bool saturated = false;
  const word::Word w = block_.to_word(cell, physical, &saturated);
  if (saturated) {
    const common::CellSpec* spec = block_.covering(cell);
    record({"interface", "UTIL2", spec ? std::string(spec->name) : std::to_string(cell), "UTIL2", "scale",
            fmt::format("{} does not fit the 18-bit word: saturated to {}", physical, w.value()), frames_});
  }
  if (emulator_master_) machine_->write(address_of(cell), w);
  else words_.at(index) = w;
}

void Avionics::set_word(int cell, word::Word w) {
  const auto index = static_cast<std::size_t>(cell) - 1;
  if (float_master_) floats_.at(index) = block_.to_physical(cell, w);
  else if (emulator_master_) machine_->write(address_of(cell), w);
  else words_.at(index) = w;
}

word::Word Avionics::word(int cell) const {
  const auto index = static_cast<std::size_t>(cell) - 1;
  if (float_master_) return block_.to_word(cell, floats_.at(index));
  if (emulator_master_) return machine_->read(address_of(cell));
  return words_.at(index);
}

double Avionics::get(int cell) const {
  if (float_master_) return floats_.at(static_cast<std::size_t>(cell) - 1);
  return block_.to_physical(cell, word(cell));
}

void Avionics::frame() {
  context_.set_frame(frames_);
  const double before = machine_ ? machine_->micros() : 0;
  if (emulator_master_) {
    call_emulated(executive_entry_, program_.executive);
  } else {
    for (Slot& s : slots_) run_slot(s);
  }
  if (machine_) {
    collect_emulator_overflows();
    time_emulated_routines();
    frame_time_.add(machine_->micros() - before, frames_);
  } else if (has_times()) {
    time_newfi_routines();
  }
  ++frames_;
}

void Avionics::observe(Observer observer) {
  if (!observable())
    throw Error("configuration " + configuration_.name + ": only a fixed common block can be observed");
  observer_ = std::move(observer);
}

void Avionics::run_slot(Slot& slot) {
  if (observer_) observer_(*slot.routine, words_);
  switch (slot.form) {
    case Form::floating:
      if (float_master_) slot.routine->floating(floats_);
      else run_float_embedded(slot);
      return;
    case Form::fixed: run_fixed(slot); return;
    case Form::emulated: run_emulated(slot); return;
  }
}

void Avionics::run_fixed(const Slot& slot) {
  if (tracing_ == Tracing::off) {
    slot.routine->fixed.untraced(words_);
    return;
  }
  const fixed::Scope scope(context_);
  slot.routine->fixed.recording(words_);
}

// Fig. 2.1: USCAL, NEWFL, SCALN.
void Avionics::run_float_embedded(const Slot& slot) {
  for (int c : slot.cells) floats_[static_cast<std::size_t>(c) - 1] = block_.to_physical(c, words_[static_cast<std::size_t>(c) - 1]);
  slot.routine->floating(floats_);
  for (int c : slot.written) {
    const double v = floats_[static_cast<std::size_t>(c) - 1];
    bool saturated = false;
    if (!std::isfinite(v)) {
      throw Error(fmt::format("frame {}: {} (float form) left {} = {}", frames_, slot.routine->name,
                              block_.covering(c) ? block_.covering(c)->name : std::string_view("?"), v));
    }
    words_[static_cast<std::size_t>(c) - 1] = block_.to_word(c, v, &saturated);
    if (saturated) {
      const common::CellSpec* spec = block_.covering(c);
      record({"scaln", std::string(slot.routine->name), spec ? std::string(spec->name) : std::to_string(c),
              std::string(slot.routine->float_source), "SCALN",
              fmt::format("{} does not fit the 18-bit word: saturated", v), frames_});
    }
  }
}

void Avionics::run_emulated(Slot& slot) {
  for (const Copy& c : slot.copy_in) machine_->write(c.address, words_[static_cast<std::size_t>(c.cell) - 1]);
  call_emulated(slot.entry, slot.routine->name);
  for (const Copy& c : slot.copy_out) words_[static_cast<std::size_t>(c.cell) - 1] = machine_->read(c.address);
}

void Avionics::call_emulated(std::uint32_t entry, std::string_view what) {
  const emu::CallResult r = machine_->call(entry, emu::kFrameMicros);
  if (r.stop == emu::Stop::returned) return;
  const std::string why = r.stop == emu::Stop::fault && machine_->fault() ? machine_->fault()->message()
                                                                           : std::string(emu::stop_name(r.stop));
  throw Error(fmt::format("configuration {}, frame {}: 1819A {} did not return: {}", configuration_.name, frames_,
                          what, why));
}

void Avionics::collect_emulator_overflows() {
  const auto& events = machine_->overflows();
  for (; emulator_overflows_seen_ < events.size(); ++emulator_overflows_seen_) {
    const emu::OverflowEvent& e = events[emulator_overflows_seen_];
    OverflowRecord r;
    r.source = "emulator";
    r.routine = machine_->routines()[e.routine].name;
    r.where = source_line(emulated_->image, e.address);
    r.operation = e.instruction ? std::string(e.instruction->mnemonic) : "?";
    r.description = machine_->describe(e);
    r.frame = frames_;
    r.cell = operand_cell(e.address);
    record(std::move(r));
  }
}

// The STL cell an instruction's memory operand names (y in the bank of the instruction), if any.
std::string Avionics::operand_cell(std::uint32_t instruction_address) const {
  const word::Word w = machine_->read(instruction_address);
  const isa::Instruction* in = isa::decode(w);
  if (!in || in->operand != isa::Operand::memory) return {};
  const std::uint32_t bank = emulated_->machine.bank_words;
  const std::uint32_t ea = instruction_address / bank * bank + (w.bits() & 07777u);
  const auto it = std::find(emulated_->address.begin(), emulated_->address.end(), ea);
  if (it == emulated_->address.end()) return {};
  const common::CellSpec* spec = block_.covering(static_cast<int>(it - emulated_->address.begin()));
  return spec ? std::string(spec->name) : std::string();
}

void Avionics::time_emulated_routines() {
  const auto& routines = machine_->routines();
  for (std::size_t i = profile_.size(); i < routines.size(); ++i) profile_.push_back({0, nullptr});
  for (std::size_t i = 1; i < routines.size(); ++i) {
    Timed& t = profile_[i];
    const std::uint64_t spent = routines[i].ref_us - t.reference;
    if (spent == 0) continue;
    t.reference = routines[i].ref_us;
    if (!t.stats) t.stats = &routine_times_[routines[i].name];
    t.stats->add(machine_->to_micros(spent), frames_);
  }
}

void Avionics::time_newfi_routines() {
  const auto& routines = context_.routines();
  for (std::size_t i = newfi_.size(); i < routines.size(); ++i) newfi_.push_back({0, nullptr});
  const double scale = (emulated_ ? emulated_->machine.cycle_micros : isa::kReferenceCycleMicros) /
                       isa::kReferenceCycleMicros;
  double frame_us = 0;
  for (std::size_t i = 0; i < routines.size(); ++i) {
    Timed& t = newfi_[i];
    const std::uint64_t total = routines[i].counts.reference_micros();
    const std::uint64_t spent = total - t.reference;
    if (spent == 0) continue;
    t.reference = total;
    if (!t.stats) t.stats = &routine_times_[routines[i].name];
    const double us = static_cast<double>(spent) * scale;
    t.stats->add(us, frames_);
    frame_us += us;
  }
  frame_time_.add(frame_us, frames_);
}

std::vector<OverflowRecord> Avionics::overflows() const {
  std::vector<OverflowRecord> all = records_;
  for (const fixed::Overflow& o : context_.overflows()) {
    OverflowRecord r;
    r.source = "newfi";
    r.routine = o.routine;
    r.cell = o.variable;
    r.where = fmt::format("{}:{}", o.where.file_name(), o.where.line());
    r.operation = std::string(fixed::operation_name(o.operation));
    r.description = o.describe();
    r.frame = o.frame;
    all.push_back(std::move(r));
  }
  return all;
}

std::uint64_t Avionics::overflow_count() const {
  return records_.size() + dropped_records_ + context_.overflow_count() +
         (machine_ ? machine_->overflow_count() - std::min<std::uint64_t>(machine_->overflow_count(), emulator_overflows_seen_) : 0);
}

}  // namespace sharp::harness
