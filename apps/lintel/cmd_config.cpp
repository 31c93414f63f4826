// lintel config: print the defaults (YAML or the Markdown reference), or check a file.
#include <cstdio>

#include "commands.hpp"
#include "lintel/pipeline/config.hpp"

namespace lintel::cli {

void addConfigCommand(CLI::App& app) {
  struct Args {
    bool dump = false, markdown = false;
    std::string check;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("config", "Print the default configuration, or check a file");
  cmd->add_flag("--dump", args->dump, "Print every key with its default as YAML");
  cmd->add_flag("--markdown", args->markdown, "Print the reference of every key (docs/config.md)");
  cmd->add_option("--check", args->check,
                  "Read a config file and print it with the defaults filled in");
  cmd->callback([args] {
    if (!args->check.empty()) {
      std::fputs(pipeline::dumpConfigYaml(pipeline::loadConfig(args->check)).c_str(), stdout);
    } else if (args->markdown) {
      std::fputs(pipeline::configMarkdown().c_str(), stdout);
    } else {
      std::fputs(pipeline::dumpConfigYaml(pipeline::Config{}).c_str(), stdout);
    }
  });
}

}  // namespace lintel::cli
