#pragma once
// `bolt robot-info` and `bolt acm`: thin CLI11 front ends over bolt::describeRobot and
// bolt::generateAcm. Bad input prints one line "bolt CMD: FILE: ELEMENT: MESSAGE" to
// stderr and throws CLI::RuntimeError(2), so CLI11_PARSE / app.exit() return exit code 2.
#include <CLI/CLI.hpp>

namespace bolt
{
/// Adds the subcommands robot-info and acm to `app`.
void registerRobotCommands(CLI::App &app);
}  // namespace bolt
