#pragma once
#include <CLI/CLI.hpp>

namespace lintel::cli {

// Each adds its subcommand to the app; the callback runs it and may throw lintel::Error.
void addInfoCommand(CLI::App& app);
void addConfigCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addMapCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addEvalTrajectoryCommand(CLI::App& app);
void addRouteCommand(CLI::App& app);
void addBimCommand(CLI::App& app);
void addViewCommand(CLI::App& app);

}  // namespace lintel::cli
