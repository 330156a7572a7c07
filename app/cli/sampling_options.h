#pragma once
//! Options shared by the sampling commands (workspace, dexterity): --pose, --tolerance, --seed,
//! --max-samples, --threads.

#include "commands.h"

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace stewart::cli {

//! A number option (nullopt when absent); false on a bad value (printed to `err`).
bool numberOption(const Arguments& args, const std::string& name, double minimum,
                  std::optional<double>& value, std::ostream& err);
//! An integer option (nullopt when absent); false on a bad value (printed to `err`).
bool integerOption(const Arguments& args, const std::string& name, long long minimum,
                   std::optional<long long>& value, std::ostream& err);

//! Read --pose, --tolerance, --seed, --max-samples (at least `min_samples`) and --threads into `options`
//! (any struct with pose, tolerance, seed, max_samples and threads members). False when one is bad (printed).
template <class Options>
bool readSamplingOptions(const Arguments& args, const Design& design, long long min_samples, Options& options,
                         std::ostream& err) {
    auto pose = poseArgument(args, design, err);
    std::optional<double> tolerance;
    std::optional<long long> seed, max_samples, threads;
    bool ok = numberOption(args, "tolerance", 0.0, tolerance, err);
    ok = integerOption(args, "seed", 0, seed, err) && ok;
    ok = integerOption(args, "max-samples", min_samples, max_samples, err) && ok;
    ok = integerOption(args, "threads", 1, threads, err) && ok;
    if (!pose || !ok)
        return false;
    options.pose = *pose;
    if (tolerance)
        options.tolerance = *tolerance;
    if (seed)
        options.seed = static_cast<std::uint64_t>(*seed);
    if (max_samples)
        options.max_samples = *max_samples;
    if (threads)
        options.threads = static_cast<int>(*threads);
    return true;
}

} // namespace stewart::cli
