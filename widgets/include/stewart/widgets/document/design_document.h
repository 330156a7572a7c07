#pragma once
//! The open document: a design file, the current pose, the undo history, the file path and whether there are
//! unsaved changes. Panels observe it through its signals and edit it only through its undoable setters; the
//! numbers it publishes (`evaluation`, `violations`, `strokeFractions`) come from the core.
//!
//! The pose is kept as a displacement from the home pose, `offset = q − (0, 0, h, 0, 0, 0)`, so that changing
//! the home height carries the platform with it; `pose()` gives the absolute pose the core works with
//! (docs/conventions.md: z absolute).

#include "stewart/io/design_file.h"
#include "stewart/kinematics/forward.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/kinematics/limits.h"
#include "stewart/model/validation.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace stewart::widgets {

//! The core's JointSide (model/validation.h): base or platform joint.
using JointSide = stewart::JointSide;

class DesignDocument : public QObject {
    Q_OBJECT
public:
    explicit DesignDocument(QObject* parent = nullptr);
    ~DesignDocument() override;

    // --- state -----------------------------------------------------------------------------------------
    //! The design file as Save writes it: design() over keptDocument() (a copy of both).
    [[nodiscard]] DesignFile designFile() const { return DesignFile{m_design, *m_kept}; }
    [[nodiscard]] const Design& design() const { return m_design; }
    //! The file's document as read (DesignFile::document: its unknown keys and their order; known keys are
    //! overwritten from design() on write). Never changed in place: open, revert, reset and restore replace
    //! it whole, so a snapshot that keeps the pointer (the autosave's) may read it on another thread.
    [[nodiscard]] std::shared_ptr<const nlohmann::ordered_json> keptDocument() const { return m_kept; }
    //! Displacement from the home pose (x, y, z − h, rx, ry, rz) [m, rad].
    [[nodiscard]] const Pose& poseOffset() const { return m_offset; }
    //! Absolute pose q = home + offset [m, rad].
    [[nodiscard]] Pose pose() const;
    //! Everything the core computes at `pose()` (ConditionMetric::Both).
    [[nodiscard]] const PoseEvaluation& evaluation() const { return m_evaluation; }
    //! Every violated limit at `pose()`, from the core's collectViolations.
    [[nodiscard]] const std::vector<Violation>& violations() const { return m_violations; }
    //! Stroke fraction of each leg (0 shortest, 1 longest allowed) from the core's strokeFraction.
    [[nodiscard]] const Vector6& strokeFractions() const { return m_strokeFractions; }
    //! `violated[i]` is true when leg i+1 violates any limit.
    [[nodiscard]] std::array<bool, 6> violatedLegs() const;

    //! Absolute path of the file, or empty for a document never saved.
    [[nodiscard]] QString filePath() const { return m_path; }
    //! The file name, or "Untitled" for a new document.
    [[nodiscard]] QString displayName() const;
    //! True when the design differs from the last saved or opened state (pose changes alone do not count:
    //! the pose is not part of the design file).
    [[nodiscard]] bool isModified() const { return m_modified; }
    [[nodiscard]] QUndoStack* undoStack() { return &m_undo; }

    // --- undoable edits --------------------------------------------------------------------------------
    //! A number identifying one interactive gesture (a slider drag). Edits of the same target that carry the
    //! same non-zero gesture merge into one undo step; gesture 0 never merges.
    quint64 newGesture() { return ++m_lastGesture; }

    //! Set a design parameter [SI] through the core's setParameter. On a problem nothing changes and the
    //! problem is returned.
    std::optional<Problem> setParameter(const ParameterSpec& spec, double value, quint64 gesture = 0);
    //! Make the optional row `spec` absent ("ideal", the row's note says what that means); undoable. No-op
    //! for a row that is not optional or already absent.
    void clearParameter(const ParameterSpec& spec);
    //! Set one joint coordinate of a general design [m]; `leg` 0..5, `axis` 0..2. Refused with the core's
    //! validate problems when the result is not a valid design, or when the design is symmetric.
    Problems setJointCoordinate(JointSide side, int leg, int axis, double value);
    //! Switch between symmetric and general geometry. To general: the joints stay where they are and become
    //! editable. To symmetric: the joints are derived again from the symmetric parameters.
    void setGeometryKind(GeometryKind kind);
    void setName(const QString& name);
    //! Replace the whole design by `after` as one undo step named `text` (several parameters at once, e.g.
    //! tuned gains). Refused with the core's validate problems; nothing changes then.
    Problems setDesign(const Design& after, const QString& text);
    //! Set one coordinate of the pose offset (0..5: x, y, z − h, rx, ry, rz) [m or rad].
    void setPoseCoordinate(int index, double value, quint64 gesture = 0);
    //! Set the whole pose offset; `text` names the undo step.
    void setPoseOffset(const Pose& offset, const QString& text);
    //! Back to the home pose.
    void goHome();
    //! What `driveLegLengths` did.
    struct LegDrive {
        //! Completed: the platform has the requested lengths. Otherwise the core's reason for stopping
        //! (a singularity approached or crossed, the mode lost, bad lengths) and the platform stays at the
        //! last pose of the path it could follow.
        ContinuationStatus status = ContinuationStatus::InvalidPath;
        double reached = 0.0; //!< fraction of the way from the old to the requested lengths [0, 1]
        //! The requested lengths break the triangle inequality through the plates: no pose has them.
        bool impossible = false;
        //! 1/κ_2 of J' where it stopped [unitless] (0 when not moved).
        double inverse_condition_number_2 = 0.0;
    };
    //! Move the platform so that its leg lengths become `lengths` (leg 1..6) [m], following the current
    //! assembly mode along the straight path of lengths (the core's followAssemblyMode): the platform never
    //! jumps to another mode, and stops short of a singularity on the way. Undoable; `gesture` merges a drag.
    LegDrive driveLegLengths(const Vector6& lengths, quint64 gesture = 0);

    // --- files -----------------------------------------------------------------------------------------
    //! Replace the document by `file` (not associated with a path, unmodified, empty history).
    void reset(const DesignFile& file);
    //! Open a design file. On problems the document is left exactly as it was and the problems returned.
    Problems open(const QString& path);
    //! Save to the current path (which must exist) through the core's atomic writeDesignFile.
    Problems save();
    //! Save to `path`; on success the document takes that path.
    Problems saveAs(const QString& path);
    //! Re-read the current file, discarding changes. On problems nothing changes.
    Problems revert();
    //! Take recovered work (autosave.h): `file` at pose `offset` [m, rad], associated with `path` (empty for
    //! a document never saved), with an empty history and marked modified — it is not saved yet.
    void restore(const DesignFile& file, const QString& path, const Pose& offset);
    //! Mark the document modified although its history says otherwise (the file on disk changed and the
    //! user kept this version): the next save is then asked for.
    void markModified();

    //! Called by the undo commands only: set the state and notify.
    void applyDesign(const Design& design);
    void applyPoseOffset(const Pose& offset);

signals:
    //! The design changed (a parameter, a joint, the kind or the name).
    void designChanged();
    //! The pose changed.
    void poseChanged();
    //! The evaluation was recomputed; emitted after designChanged / poseChanged.
    void evaluationChanged();
    //! The whole document was replaced (new, open, revert).
    void documentReplaced();
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);

private:
    void evaluate();
    void updateModified();
    void replace(DesignFile file, const QString& path);

    Design m_design;
    std::shared_ptr<const nlohmann::ordered_json> m_kept;
    Pose m_offset{};
    PoseEvaluation m_evaluation;
    std::vector<Violation> m_violations;
    Vector6 m_strokeFractions = Vector6::Zero();
    QString m_path;
    bool m_modified = false;
    quint64 m_lastGesture = 0;
    QUndoStack m_undo;
};

//! Problems as text, one line each, in the core's formatProblem form ("file:line:column: message").
QString formatProblems(const Problems& problems);

//! The example design `fileName` shipped with the application (share/stewart-designer/designs or the source
//! tree's resources/designs), or empty when not found.
QString findShippedDesign(const QString& fileName);

//! The study's tabletop design: resources/designs/tabletop-sos.stewart.json if found and valid, else
//! the core's tabletopDesign().
DesignFile tabletopDesignFile();

} // namespace stewart::widgets
