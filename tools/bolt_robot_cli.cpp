// Test driver for the robot commands alone (the real entry point is main's tools/bolt.cpp,
// which calls registerRobotCommands too).
#include "robot_commands.hpp"

int main(int argc, char **argv)
{
    CLI::App app{"bolt robot commands"};
    app.require_subcommand(1);
    bolt::registerRobotCommands(app);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
