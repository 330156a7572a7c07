#pragma once
//! The commands of stewart-cli and `runCli`, the whole command line as a function: the executable calls it
//! with std::cout and std::cerr, the tests with string streams.
//!
//! A command is one cmd_*.cpp file defining a `Command` (its name, help and options as data, and `run`) and
//! listed in the table of commands.cpp. runCli does what every command needs before `run`: --help, parsing,
//! at most one DESIGN, the required options, reading DESIGN.

#include "arguments.h"

#include "stewart/io/design_file.h"
#include "stewart/support/units.h"

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace stewart::cli {

//! Exit statuses (docs/conventions.md).
enum ExitStatus : int {
    kExitSuccess = 0,
    kExitInternal = 1, //!< an exception escaped a command: a bug
    kExitUsage = 2,    //!< bad usage: unknown option, missing argument
    kExitInvalid = 3, //!< invalid design file or argument; unreachable or singular pose where one is required
};

//! What a command's `run` gets once runCli has parsed its arguments and read DESIGN.
struct Invocation {
    const Arguments& args;
    const std::string& design_path;             //!< DESIGN as given on the command line
    const DesignFile& file;                     //!< DESIGN, read and validated
    std::ostream& out;                          //!< the result
    std::ostream& err;                          //!< problems (one per line) and warnings
    UnitSystem units = UnitSystem::Engineering; //!< of every human-readable figure (`--units`)
};

struct Command {
    std::string name;                //!< "analyze"
    std::string synopsis;            //!< "DESIGN [--pose x,y,z,rx,ry,rz] [--json]"
    std::string summary;             //!< one line
    std::string details;             //!< paragraphs after the option list (output, exit status)
    std::vector<OptionSpec> options; //!< in help order; --help is implicit
    int (*run)(const Invocation& invocation) = nullptr; //!< returns an ExitStatus
};

//! Every command, in the order `stewart-cli --help` lists them (the table in commands.cpp).
const std::vector<Command>& allCommands();

//! The command named `name`, or nullptr.
const Command* findCommand(std::string_view name);

//! Full help of one command, as `stewart-cli NAME --help` prints it.
std::string commandHelp(const Command& command);

//! Run stewart-cli with `args` (argv without the program name): the result on `out`, problems on `err`.
//! Also `--help` (the command list) and `--version`. Returns the exit status.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

} // namespace stewart::cli
