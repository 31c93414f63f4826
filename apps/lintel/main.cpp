// The lintel command-line program: subcommands compose the library's stages. Errors from the
// library arrive as lintel::Error and leave as one line on stderr with a non-zero exit.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "lintel/core/error.hpp"

int main(int argc, char** argv) {
  // Library warnings go to stderr; stdout carries only results.
  auto logger = spdlog::stderr_color_mt("lintel");
  logger->set_pattern("%^%l%$: %v");
  spdlog::set_default_logger(logger);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const lintel::Error& e) {
    std::fprintf(stderr, "lintel: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lintel: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
