#include "view_sync.h"

#include "stewart/kinematics/inverse.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/render/platform_view.h"

#include <algorithm>

namespace stewart::widgets {

namespace {

//! Size of the mechanism for the camera: the largest joint distance from B's or P's origin, or the home
//! height [m].
double designExtent(const Design& design) {
    double extent = design.home_height;
    for (int i = 0; i < kLegCount; ++i)
        extent = std::max({extent, design.base_joints.col(i).norm(), design.platform_joints.col(i).norm()});
    return extent;
}

} // namespace

ViewSync::ViewSync(DesignDocument* document, PlatformView* view, QObject* parent)
    : QObject(parent), m_document(document), m_view(view), m_fittedExtent(designExtent(document->design())) {
    connect(m_document, &DesignDocument::evaluationChanged, this, &ViewSync::update);
    connect(m_document, &DesignDocument::documentReplaced, this, [this] {
        m_view->resetCamera();
        m_fittedExtent = designExtent(m_document->design());
    });
}

ViewSync::~ViewSync() = default;

void ViewSync::update() {
    m_view->showState(m_document->design(), m_document->evaluation().legs, m_document->violatedLegs());
    // A design that grows out of the view (or shrinks to a speck) is fitted again.
    const double extent = designExtent(m_document->design());
    if (extent > kRefitFactor * m_fittedExtent || kRefitFactor * extent < m_fittedExtent) {
        m_view->resetCamera();
        m_fittedExtent = extent;
        ++m_cameraFits;
    }
}

void ViewSync::showPose(const Pose& pose) {
    LegState legs;
    inverseKinematics(m_document->design(), pose, legs);
    m_view->showState(m_document->design(), legs, {});
}

} // namespace stewart::widgets
