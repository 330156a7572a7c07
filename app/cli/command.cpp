#include "command.h"

#include "output.h"

#include "stewart/io/unknown_keys.h"
#include "stewart/support/version.h"

#include <exception>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>

namespace stewart::cli {
namespace {

void usage(std::ostream& out) {
    out << "usage: stewart-cli COMMAND DESIGN [options]\n\n"
           "Design and analysis of Stewart platforms; SI units in files and --json output.\n\ncommands:\n";
    for (const auto& c : allCommands())
        out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary
            << "\n";
    out << "\n'stewart-cli COMMAND --help' documents each command's options and units.\n"
           "exit status: 0 success, 2 bad usage, 3 invalid design file or argument.\n";
}

bool isHelp(const std::string& arg) {
    return arg == "--help" || arg == "-h";
}

//! Why `args` lacks a required option of `command`: "--kind position|orientation is required" (one required
//! option, shown with its value), "--x, --y and --metric are required" (several); nullopt when none is
//! missing.
std::optional<std::string> missingRequired(const Command& command, const Arguments& args) {
    std::vector<const OptionSpec*> required;
    bool missing = false;
    for (const auto& o : command.options)
        if (o.required) {
            required.push_back(&o);
            missing = missing || (o.value_name.empty() ? !args.flag(o.name) : !args.value(o.name));
        }
    if (!missing)
        return std::nullopt;
    if (required.size() == 1) {
        const OptionSpec& o = *required.front();
        return "--" + o.name + (o.value_name.empty() ? "" : " " + o.value_name) + " is required";
    }
    std::string names;
    for (size_t i = 0; i < required.size(); ++i)
        names += (i == 0 ? "" : i + 1 == required.size() ? " and " : ", ") + ("--" + required[i]->name);
    return names + " are required";
}

//! DESIGN (the first positional argument), or nullopt with every problem printed to `err` (one per line).
std::optional<DesignFile> loadDesign(const Arguments& args, std::ostream& err) {
    if (args.positional.empty()) {
        err << "stewart-cli: missing DESIGN (a *.stewart.json file)\n";
        return std::nullopt;
    }
    auto r = readDesignFile(args.positional.front());
    printProblems(err, r.problems);
    if (!r.ok())
        return std::nullopt;
    printProblems(err, unknownKeyWarnings(*r.value, args.positional.front()), "warning: ");
    return std::move(*r.value);
}

int runCommand(const Command& command, const std::vector<std::string>& args, std::ostream& out,
               std::ostream& err) {
    for (const auto& a : args)
        if (isHelp(a)) {
            out << commandHelp(command);
            return kExitSuccess;
        }
    // --units is every command's (one formatter prints every figure): taken out before the command's own
    // options are parsed.
    std::vector<std::string> rest;
    UnitSystem units = UnitSystem::Engineering;
    for (size_t i = 0; i < args.size(); ++i) {
        std::optional<std::string> value;
        if (args[i] == "--units") {
            if (i + 1 >= args.size()) {
                err << "stewart-cli " << command.name
                    << ": --units needs a value: " << enumNameList<UnitSystem>(", ", " or ") << "\n";
                return kExitUsage;
            }
            value = args[++i];
        } else if (args[i].starts_with("--units=")) {
            value = args[i].substr(8);
        } else {
            rest.push_back(args[i]);
            continue;
        }
        const auto system = enumFromName<UnitSystem>(*value);
        if (!system) {
            err << "stewart-cli " << command.name << ": --units: expected "
                << enumNameList<UnitSystem>(", ", " or ") << ", got '" << *value << "'\n";
            return kExitUsage;
        }
        units = *system;
    }
    std::string error;
    const auto parsed = parseArguments(rest, command.options, error);
    if (!parsed) {
        err << "stewart-cli " << command.name << ": " << error << "\n"
            << "usage: stewart-cli " << command.name << " " << command.synopsis << "\n";
        return kExitUsage;
    }
    // Any exception is a bug, reported as such rather than as a crash; expected failures are problems.
    try {
        if (parsed->positional.size() > 1) {
            err << "stewart-cli " << command.name << ": one DESIGN expected, got "
                << parsed->positional.size() << " arguments\n";
            return kExitUsage;
        }
        if (const auto missing = missingRequired(command, *parsed)) {
            err << "stewart-cli " << command.name << ": " << *missing << "\n";
            return kExitUsage;
        }
        const auto file = loadDesign(*parsed, err);
        if (!file)
            return kExitInvalid;
        return command.run(Invocation{*parsed, parsed->positional.front(), *file, out, err, units});
    } catch (const std::exception& e) {
        err << "stewart-cli " << command.name << ": internal error: " << e.what() << "\n";
        return kExitInternal;
    }
}

} // namespace

const Command* findCommand(std::string_view name) {
    for (const auto& c : allCommands())
        if (c.name == name)
            return &c;
    return nullptr;
}

std::string commandHelp(const Command& c) {
    std::ostringstream s;
    s << "usage: stewart-cli " << c.name << " " << c.synopsis << "\n\n" << c.summary << "\n\noptions:\n";
    for (const auto& o : c.options) {
        std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
        s << std::left << std::setw(34) << left << " " << o.help << "\n";
    }
    s << std::left << std::setw(34) << "  --units si|engineering"
      << " "
      << "units of the readable output (default engineering: mm, deg); --json is SI\n";
    s << std::left << std::setw(34) << "  --help"
      << " "
      << "show this help\n";
    if (!c.details.empty())
        s << "\n" << c.details;
    return s.str();
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        usage(err);
        return kExitUsage;
    }
    if (isHelp(args[0]) || args[0] == "help") {
        usage(out);
        return kExitSuccess;
    }
    if (args[0] == "--version") {
        out << "stewart-cli " << kVersion << "\n";
        return kExitSuccess;
    }
    if (const Command* command = findCommand(args[0]))
        return runCommand(*command, {args.begin() + 1, args.end()}, out, err);
    err << "stewart-cli: unknown command '" << args[0] << "'\n";
    usage(err);
    return kExitUsage;
}

} // namespace stewart::cli
