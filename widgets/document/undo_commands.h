#pragma once
//! Undo commands of the design document. Each stores the state before and after, so undo and redo are exact.
//! Consecutive commands of one gesture (a slider drag) on the same target merge into one undo step.

#include "stewart/widgets/document/design_document.h"

#include <QUndoCommand>

namespace stewart::widgets {

//! Base of every document command: says whether it changes the design (saved in the file) or only the pose.
class DocumentCommand : public QUndoCommand {
public:
    using QUndoCommand::QUndoCommand;
    [[nodiscard]] virtual bool changesDesign() const = 0;
};

//! Replaces the design (parameters, joints, kind, name). `target` names what is edited, for merging.
class DesignEditCommand : public DocumentCommand {
public:
    DesignEditCommand(DesignDocument* document, Design before, Design after, QString target, quint64 gesture,
                      const QString& text);
    void redo() override;
    void undo() override;
    [[nodiscard]] int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;
    [[nodiscard]] bool changesDesign() const override { return true; }

private:
    DesignDocument* m_document;
    Design m_before;
    Design m_after;
    QString m_target;
    quint64 m_gesture;
};

//! Replaces the pose offset.
class PoseEditCommand : public DocumentCommand {
public:
    PoseEditCommand(DesignDocument* document, Pose before, Pose after, int target, quint64 gesture,
                    const QString& text);
    void redo() override;
    void undo() override;
    [[nodiscard]] int id() const override { return 2; }
    bool mergeWith(const QUndoCommand* other) override;
    [[nodiscard]] bool changesDesign() const override { return false; }

private:
    DesignDocument* m_document;
    Pose m_before;
    Pose m_after;
    int m_target;
    quint64 m_gesture;
};

} // namespace stewart::widgets
