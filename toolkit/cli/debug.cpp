// `sharp debug IMAGE [-f FILE]`: the interactive emulator console (toolkit/emu/console.hpp).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "emu/console.hpp"
#include "emu/machine.hpp"
#include "image/image_io.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

struct DebugArgs {
  std::string image;
  std::string script;
};

void run_debug(const DebugArgs& args) {
  image::Image image = image::load(args.image);
  emu::Machine m;
  m.load(image);
  emu::Console console(m, std::move(image), std::cout);
  bool more = true;
  if (!args.script.empty()) {
    try {
      more = console.run_file(args.script);
    } catch (const Error& e) {
      throw Error(fmt::format("-f: {}", e.what()));
    }
  }
  if (more) console.run_script(std::cin, "", isatty(STDIN_FILENO) != 0);
  if (console.errors() != 0)
    throw Error(fmt::format("{} command{} failed", console.errors(), console.errors() == 1 ? "" : "s"));
}

}  // namespace

void add_debug_command(CLI::App& app) {
  auto args = std::make_shared<DebugArgs>();
  auto* cmd = app.add_subcommand("debug", "the 1819A emulator console (step, break, examine, ...)");
  cmd->add_option("IMAGE", args->image, "memory image (sharp asm -o)")->required();
  cmd->add_option("-f,--file", args->script, "execute this command file first");
  cmd->callback([args] { run_debug(*args); });
}

}  // namespace sharp::cli
