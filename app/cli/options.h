#pragma once
//! Reading the values of a command's options. Options several commands share are specified here once, and
//! an `OptionReader` turns values into numbers, integers, poses and enum values: each bad value prints one
//! line on stderr ("--NAME: 'VALUE': expected ...") and marks the reader, so a command reports every bad
//! option at once and then fails with exit status 3.

#include "arguments.h"

#include "stewart/model/design.h"
#include "stewart/support/enum_names.h"

#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stewart::cli {

//! `text` split at every `separator`; empty pieces are kept ("a,,b" gives "a", "", "b").
std::vector<std::string> split(std::string_view text, char separator);

//! Whether the file `path` of option --`option` may be written: it does not exist, or --force is given.
//! When not, says so on `err` ("--OPTION: PATH: exists already; not overwritten (add --force)"): nothing is
//! written over an existing file unless asked.
bool mayOverwrite(const Arguments& args, std::ostream& err, std::string_view option, const std::string& path);

//! --json, a flag of every command.
OptionSpec jsonOption();
//! --pose x,y,z,rx,ry,rz.
OptionSpec poseOption();
//! --tolerance T of the sampling commands.
OptionSpec toleranceOption();
//! --threads N of the commands that compute on a worker pool.
OptionSpec threadsOption();

//! The integers an integer option accepts.
struct IntegerRange {
    long long minimum = 0;
    long long maximum = std::numeric_limits<long long>::max();
    //! What the error says was expected; empty: "an integer >= MINIMUM".
    std::string expected;
};

//! The values --threads accepts: 1 .. kMaxWorkerThreads (support/limits.h).
IntegerRange threadsRange();

//! How the error of an enum option lists the accepted names: `lead`, then the names of the enum's table in
//! the core (enum_names.h) joined by `separator` and, before the last, `last`.
struct NameList {
    std::string_view lead = "expected ";
    std::string_view separator = ", ";
    std::string_view last = " or ";
};

class OptionReader {
public:
    OptionReader(const Arguments& args, std::ostream& err) : args_(args), err_(err) {}

    //! A pose option (--pose, or `name`), or the design's home pose when it is not given; nullopt when bad.
    std::optional<Pose> pose(const Design& design, std::string_view name = "pose");

    //! Option `name` as one number >= `minimum` into `value`, which is left alone when the option is not
    //! given. False when bad.
    bool number(std::string_view name, double minimum, double& value);

    //! Option `name` as an integer in `range` into `value` (any integer type), which is left alone when the
    //! option is not given. False when bad.
    template <class T> bool integer(std::string_view name, const IntegerRange& range, T& value) {
        const auto v = integerValue(name, range);
        if (v)
            value = static_cast<T>(*v);
        return v || !args_.value(name);
    }
    //! The same for an integer >= `minimum` ("expected an integer >= MINIMUM").
    template <class T> bool integer(std::string_view name, long long minimum, T& value) {
        IntegerRange range;
        range.minimum = minimum;
        return integer(name, range, value);
    }

    //! Option `name` as one of the names of enum E into `value`, which is left alone when the option is not
    //! given. False when bad.
    template <class E> bool choice(std::string_view name, E& value, const NameList& names = {}) {
        const auto text = args_.value(name);
        if (!text)
            return true;
        if (const auto v = enumFromName<E>(*text)) {
            value = *v;
            return true;
        }
        invalid(name, std::string(names.lead) + enumNameList<E>(names.separator, names.last));
        return false;
    }

    //! Print "--NAME: 'VALUE': `why`" for option `name` (which must be given) and mark the reader bad.
    void invalid(std::string_view name, std::string_view why);

    //! No bad value so far.
    [[nodiscard]] bool ok() const { return ok_; }

private:
    std::optional<long long> integerValue(std::string_view name, const IntegerRange& range);

    const Arguments& args_;
    std::ostream& err_;
    bool ok_ = true;
};

//! --pose, --tolerance, --seed, --max-samples (at least `min_samples`; the core refuses more than
//! kMaxSamples) and --threads (1 .. kMaxWorkerThreads) into `options` (any struct with pose, tolerance, seed,
//! max_samples and threads members). False when one is bad.
template <class Options>
bool readSamplingOptions(OptionReader& read, const Design& design, long long min_samples, Options& options) {
    const auto pose = read.pose(design);
    read.number("tolerance", 0.0, options.tolerance);
    read.integer("seed", 0, options.seed);
    read.integer("max-samples", min_samples, options.max_samples);
    read.integer("threads", threadsRange(), options.threads);
    if (pose)
        options.pose = *pose;
    return read.ok();
}

} // namespace stewart::cli
