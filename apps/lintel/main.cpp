// The lintel command-line program: subcommands compose the library's stages. Errors from the
// library arrive as lintel::Error and leave as one line on stderr with a non-zero exit.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "commands.hpp"
#include "lintel/core/error.hpp"
#include "progress.hpp"
#include "unknown_words.hpp"

namespace {
// Every error leaves as one line on stderr and exit code 1.
int fail(const std::string& message) {
  std::fprintf(stderr, "lintel: error: %s\n", message.c_str());
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  // Library warnings go to stderr; stdout carries only results.
  auto logger = spdlog::stderr_color_mt("lintel");
  logger->set_pattern("%^%l%$: %v");
  spdlog::set_default_logger(logger);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);

  lintel::cli::installInterruptHandlers();
  CLI::App app{"Lintel: passage-aware structural mapping for RGB-D sequences"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "lintel 0.1.0");
  lintel::cli::addInfoCommand(app);
  lintel::cli::addConfigCommand(app);
  lintel::cli::addDemoCommand(app);
  lintel::cli::addSimulateCommand(app);
  lintel::cli::addMapCommand(app);
  lintel::cli::addEvalCommand(app);
  lintel::cli::addEvalTrajectoryCommand(app);
  lintel::cli::addRouteCommand(app);
  lintel::cli::addViewCommand(app);
  lintel::cli::addBimCommand(app);
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (const auto unknown = lintel::cli::findUnknownWord(app, args)) return fail(*unknown);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RequiredError& e) {
    // With no command at all CLI11 says "A subcommand is required".
    if (app.get_subcommands().empty()) return fail("a command is required; see lintel --help");
    return fail(e.what());
  } catch (const CLI::ParseError& e) {
    return fail(e.what());  // README: one line and exit code 1 for every error
  } catch (const lintel::cli::Interrupted& e) {
    std::fprintf(stderr, "lintel: %s\n", e.what());
    return 128 + e.signal;
  } catch (const lintel::Error& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lintel: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
