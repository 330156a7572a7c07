#include "undo_commands.h"

#include <utility>

namespace stewart::widgets {

DesignEditCommand::DesignEditCommand(DesignDocument* document, Design before, Design after, QString target,
                                     quint64 gesture, const QString& text)
    : DocumentCommand(text), m_document(document), m_before(std::move(before)), m_after(std::move(after)),
      m_target(std::move(target)), m_gesture(gesture) {}

void DesignEditCommand::redo() {
    m_document->applyDesign(m_after);
}
void DesignEditCommand::undo() {
    m_document->applyDesign(m_before);
}

bool DesignEditCommand::mergeWith(const QUndoCommand* other) {
    const auto* edit = dynamic_cast<const DesignEditCommand*>(other);
    if (edit == nullptr || m_gesture == 0 || edit->m_gesture != m_gesture || edit->m_target != m_target)
        return false;
    m_after = edit->m_after;
    return true;
}

PoseEditCommand::PoseEditCommand(DesignDocument* document, Pose before, Pose after, int target,
                                 quint64 gesture, const QString& text)
    : DocumentCommand(text), m_document(document), m_before(before), m_after(after), m_target(target),
      m_gesture(gesture) {}

void PoseEditCommand::redo() {
    m_document->applyPoseOffset(m_after);
}
void PoseEditCommand::undo() {
    m_document->applyPoseOffset(m_before);
}

bool PoseEditCommand::mergeWith(const QUndoCommand* other) {
    const auto* edit = dynamic_cast<const PoseEditCommand*>(other);
    if (edit == nullptr || m_gesture == 0 || edit->m_gesture != m_gesture || edit->m_target != m_target)
        return false;
    m_after = edit->m_after;
    // A drag that ends where it started is no step at all.
    setObsolete(m_after == m_before);
    return true;
}

} // namespace stewart::widgets
