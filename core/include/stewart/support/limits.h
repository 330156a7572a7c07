#pragma once
//! Limits on requests from outside (CLI options, GUI fields, files): each bounds the memory or the time one
//! request can take, and a request beyond one is refused by the core's validation, with the limit named, so
//! the CLI and the GUI refuse alike (docs/reliability.md, "Large inputs"). Limits kept next to their module:
//! kMaxMapAxisCount (workspace/map.h), kMaxGridResolution (workspace/boundary.h), kMaxDesignFileBytes and
//! kMaxDesignNesting (io/design_file.h).

#include "stewart/support/problems.h"

#include <cstdint>
#include <optional>
#include <string_view>

namespace stewart {

//! Samples of one sampled integral (workspace volume, dexterity indices), all replicas together [count]:
//! 2^28 ≈ 2.7e8 pose evaluations, minutes on a few cores; the defaults stop at 2^23 and 2^22.
inline constexpr std::int64_t kMaxSamples = std::int64_t{1} << 28;
//! Independent randomised replicas of a sampled integral [count] (the default is 16).
inline constexpr int kMaxReplicas = 1024;
//! Samples per edge of a face grid when a workspace box is grown [count] (a 6D face holds its square per
//! edge); the defaults are 24 and 6.
inline constexpr int kMaxFaceResolution = 64;
//! Worker threads of one computation (`threads` options, `--threads`) [count]; 0 = all cores.
inline constexpr int kMaxWorkerThreads = 256;

//! The problem of a count outside `minimum` .. `maximum` at `path` ("must be 2 .. 1024 (the limit), got
//! 5000"), or nullopt when it is inside. `maximum` is the documented limit the message names.
std::optional<Problem> countProblem(std::string_view path, long long value, long long minimum,
                                    long long maximum);

} // namespace stewart
