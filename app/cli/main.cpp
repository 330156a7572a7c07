// stewart-cli: the scriptable twin of Stewart Designer. Each subcommand is a cmd_*.cpp file.
#include "commands.h"

#include <iostream>

using namespace stewart::cli;

namespace {

void usage(std::ostream& out) {
    out << "usage: stewart-cli COMMAND DESIGN [options]\n\n"
           "Design and analysis of Stewart platforms; SI units in files and --json output.\n\ncommands:\n";
    for (const auto& c : commands())
        out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary
            << "\n";
    out << "\n'stewart-cli COMMAND --help' documents each command's options and units.\n"
           "exit status: 0 success, 2 bad usage, 3 invalid design file or argument.\n";
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        usage(std::cerr);
        return kExitUsage;
    }
    if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        usage(std::cout);
        return kExitSuccess;
    }
    for (const auto& c : commands()) {
        if (c.name != args[0])
            continue;
        std::vector<std::string> rest(args.begin() + 1, args.end());
        for (const auto& a : rest)
            if (a == "--help" || a == "-h") {
                std::cout << commandHelp(c);
                return kExitSuccess;
            }
        std::string error;
        auto parsed = parseArguments(rest, c.options, error);
        if (!parsed) {
            std::cerr << "stewart-cli " << c.name << ": " << error << "\n"
                      << "usage: stewart-cli " << c.name << " " << c.synopsis << "\n";
            return kExitUsage;
        }
        try {
            return c.run(*parsed, std::cout, std::cerr);
        } catch (const std::exception& e) {
            std::cerr << "stewart-cli " << c.name << ": internal error: " << e.what() << "\n";
            return 1;
        }
    }
    std::cerr << "stewart-cli: unknown command '" << args[0] << "'\n";
    usage(std::cerr);
    return kExitUsage;
}
