#include "asm/source_files.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "asm/directives.hpp"

namespace sharp::assembler {
namespace {

constexpr std::size_t kMaxIncludeDepth = 16;

class Reader {
 public:
  explicit Reader(const SourceOptions& options) : options_(options) {}

  void read_file(const std::filesystem::path& path, const std::optional<SourcePos>& included_at) {
    const std::optional<std::string> text = contents(path);
    if (!text) {
      const SourcePos where = included_at.value_or(SourcePos{path.generic_string(), 0, 0});
      return note(where, fmt::format("cannot read '{}'", path.generic_string()));
    }
    stack_.push_back(path.lexically_normal());
    const int instance = next_instance_++;
    std::istringstream in(*text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      add_line({path.generic_string(), number, 0}, std::move(line), instance, path);
    }
    stack_.pop_back();
  }

  SourceSet take() { return std::move(set_); }

 private:
  void note(const SourcePos& where, const std::string& message) {
    set_.diagnostics.push_back({set_.lines.size(), SourceError(where, message)});
  }

  void add_line(const SourcePos& pos, std::string text, int instance, const std::filesystem::path& file) {
    SourceLine line{pos, std::move(text), instance, std::nullopt};
    try {
      line.fields = split_line(line.text, pos);
    } catch (const SourceError& e) {
      set_.diagnostics.push_back({set_.lines.size(), e});
    }
    const DirectiveInfo* directive =
        line.fields && line.fields->statement ? find_directive(line.fields->operation.text) : nullptr;
    const bool is_include = directive && directive->directive == Directive::INCLUDE;
    std::optional<SplitLine> fields = is_include ? line.fields : std::nullopt;
    set_.lines.push_back(std::move(line));
    if (fields) include(*fields, pos, file);
  }

  void include(const SplitLine& fields, const SourcePos& pos, const std::filesystem::path& from) {
    const SourcePos at{pos.file, pos.line, fields.operation.column};
    if (fields.label.present()) return note({pos.file, pos.line, 1}, "INCLUDE takes no label");
    if (!fields.operand.present()) return note(at, "INCLUDE needs a file: INCLUDE'PATH");
    const SourcePos operand_at{pos.file, pos.line, fields.operand.column};
    const std::filesystem::path path = resolve(fields.operand.text, from);
    for (const auto& open : stack_)
      if (open == path.lexically_normal())
        return note(operand_at, fmt::format("'{}' includes itself", fields.operand.text));
    if (stack_.size() >= kMaxIncludeDepth)
      return note(operand_at, fmt::format("includes nested deeper than {}", kMaxIncludeDepth));
    read_file(path, operand_at);
  }

  // Next to the including file first, then in the include directories, then a memory file named
  // as written (a generated include, such as the STL common's, that no folder holds); the first
  // that exists.
  std::filesystem::path resolve(const std::string& name, const std::filesystem::path& from) const {
    const std::filesystem::path nearby = (from.parent_path() / name).lexically_normal();
    if (exists(nearby)) return nearby;
    for (const auto& dir : options_.include_dirs) {
      const std::filesystem::path candidate = (dir / name).lexically_normal();
      if (exists(candidate)) return candidate;
    }
    const std::filesystem::path as_written = std::filesystem::path(name).lexically_normal();
    if (options_.memory_files && options_.memory_files->contains(as_written)) return as_written;
    return nearby;
  }

  bool exists(const std::filesystem::path& p) const {
    if (options_.memory_files && options_.memory_files->contains(p)) return true;
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec);
  }

  std::optional<std::string> contents(const std::filesystem::path& path) const {
    if (options_.memory_files) {
      const auto it = options_.memory_files->find(path.lexically_normal());
      if (it != options_.memory_files->end()) return it->second;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  const SourceOptions& options_;
  SourceSet set_;
  std::vector<std::filesystem::path> stack_;
  int next_instance_ = 0;
};

}  // namespace

SourceSet read_sources(const std::vector<std::filesystem::path>& files, const SourceOptions& options) {
  Reader reader(options);
  for (const auto& file : files) reader.read_file(file, std::nullopt);
  return reader.take();
}

}  // namespace sharp::assembler
