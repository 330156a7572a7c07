#pragma once
//! Keeps the 3D view in step with the document: the legs (violated ones marked) at every evaluation, the
//! camera reset for a new document and fitted again when the design grows or shrinks by more than
//! kRefitFactor, and a pose drawn without touching the document (the Dynamics dock's replay).

#include "stewart/model/pose.h"

#include <QObject>

namespace stewart::widgets {

class DesignDocument;
class PlatformView;

class ViewSync : public QObject {
    Q_OBJECT
public:
    //! The camera fits the mechanism again when its size changes by more than this factor since the last fit.
    static constexpr double kRefitFactor = 1.4;

    ViewSync(DesignDocument* document, PlatformView* view, QObject* parent);
    ~ViewSync() override;
    //! Draw the document's design at its pose.
    void update();
    //! Draw the design at `pose` (the document keeps its own).
    void showPose(const Pose& pose);
    //! How often the camera was fitted again because the design grew or shrank.
    [[nodiscard]] int cameraRefits() const { return m_cameraFits; }

private:
    DesignDocument* m_document;
    PlatformView* m_view;
    double m_fittedExtent = 0.0; //!< designExtent when the camera was last fitted [m]
    int m_cameraFits = 0;
};

} // namespace stewart::widgets
