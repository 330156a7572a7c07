#pragma once
//! Reference trajectories q_ref(t) for the simulated run (docs/dynamics.md): offsets from a start pose on one
//! axis — a step, a sine, a linear chirp — or the poses of a CSV file of `t,x,y,z,rx,ry,rz` (absolute poses,
//! linearly interpolated, held after the last row). Times in s from 0, amplitudes in m or rad.

#include "stewart/dynamics/equation_of_motion.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace stewart::control {

enum class ReferenceKind { Step, Sine, Chirp, File };
inline constexpr EnumName<ReferenceKind> kReferenceKindNames[]{{ReferenceKind::Step, "step"},
                                                               {ReferenceKind::Sine, "sine"},
                                                               {ReferenceKind::Chirp, "chirp"},
                                                               {ReferenceKind::File, "file"}};
constexpr std::span<const EnumName<ReferenceKind>> enumNames(ReferenceKind) {
    return kReferenceKindNames;
}

struct Reference {
    ReferenceKind kind = ReferenceKind::Step;
    Pose start;                  //!< the start pose; step/sine/chirp add their offset to it
    int axis = 2;                //!< 0..5: x y z rx ry rz (step, sine, chirp)
    double amplitude = 1e-6;     //!< [m or rad]
    double step_time = 0.0;      //!< step: time of the step [s]
    double frequency = 100.0;    //!< sine [Hz]
    double chirp_start = 10.0;   //!< chirp: f0 [Hz]
    double chirp_end = 1000.0;   //!< chirp: f1 [Hz], reached at `chirp_duration`
    double chirp_duration = 0.1; //!< [s]
    std::vector<double> times;   //!< file: row times [s], increasing
    std::vector<Vector6> poses;  //!< file: row poses [m, rad]

    //! q_ref(t) [m, rad].
    [[nodiscard]] Pose at(double t) const;
    //! The axis the reference moves most (its own axis, or for a file the largest excursion).
    [[nodiscard]] int mainAxis() const;
};

//! `step:AXIS:AMPLITUDE[:START]`, `sine:AXIS:AMPLITUDE:FREQUENCY`, `chirp:AXIS:AMPLITUDE:F0:F1` (the sweep
//! lasts `duration`) or `file:PATH.csv`. Problems name the part of SPEC, or the CSV file and line.
Result<Reference> parseReference(std::string_view spec, const Pose& start, double duration);

//! Reads `t,x,y,z,rx,ry,rz` rows (a header line and `#` comments allowed); problems name the file and line.
//! A file beyond kMaxReferenceCsvBytes is refused unread, beyond kMaxReferenceCsvRows rows refused
//! (control/request_limits.h).
Result<Reference> readReferenceCsv(const std::filesystem::path& path, const Pose& start);

//! The rows of CSV `text` as readReferenceCsv reads a file's; `name` is the file named in problems. At most
//! kMaxReferenceCsvProblems problems are listed, then their count.
Result<Reference> parseReferenceCsv(std::string_view text, const std::string& name, const Pose& start);

//! A problem when q_ref leaves the workspace in [0, duration] (checked every `step` s and at every file row):
//! "at t = 0.0123 s the reference needs leg 3 length 0.41 m, beyond limits.leg_length_max 0.4 m".
std::optional<Problem> checkReference(const Design& design, const Reference& reference, double duration,
                                      double step);

} // namespace stewart::control
