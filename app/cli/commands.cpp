// The table of stewart-cli's commands.
//
// An explicit table rather than self-registration from each cmd_*.cpp: stewart_cli is a static library, and
// the linker leaves out an object file that nothing refers to, so a command registered by a static
// initialiser would silently vanish from stewart-cli and the tests. The table also fixes the order in which
// `stewart-cli --help` lists the commands. A new command: its cmd_NAME.cpp defining `Command NAMECommand()`,
// its line in CMakeLists.txt, and its two lines here (test_cli_commands fails on a cmd_*.cpp missing here).
#include "command.h"

namespace stewart::cli {

Command analyzeCommand();   // cmd_analyze.cpp
Command sizeCommand();      // cmd_size.cpp
Command mapCommand();       // cmd_map.cpp
Command workspaceCommand(); // cmd_workspace.cpp
Command dexterityCommand(); // cmd_dexterity.cpp
Command fkCommand();        // cmd_fk.cpp
Command simulateCommand();  // cmd_simulate.cpp
Command modesCommand();     // cmd_modes.cpp
Command responseCommand();  // cmd_response.cpp
Command tuneCommand();      // cmd_tune.cpp
Command optimizeCommand();  // cmd_optimize.cpp
Command reportCommand();    // cmd_report.cpp
Command exportCommand();    // cmd_export.cpp
Command chooseCommand();    // cmd_choose.cpp

const std::vector<Command>& allCommands() {
    static const std::vector<Command> all{
        analyzeCommand(),  sizeCommand(),     mapCommand(),    workspaceCommand(), dexterityCommand(),
        fkCommand(),       simulateCommand(), modesCommand(),  responseCommand(),  tuneCommand(),
        optimizeCommand(), reportCommand(),   exportCommand(), chooseCommand(),
    };
    return all;
}

} // namespace stewart::cli
