#include "unavailable_view.h"

#include <QLabel>
#include <QVBoxLayout>

namespace stewart::widgets {

UnavailableView::UnavailableView(const QString& reason, QWidget* parent) : PlatformView(parent) {
    label_ = new QLabel(QStringLiteral("3D view unavailable: %1").arg(reason), this);
    label_->setAlignment(Qt::AlignCenter);
    label_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(label_);
}

void UnavailableView::showState(const Design&, const LegState&, const std::array<bool, 6>&) {}
void UnavailableView::setCameraPreset(CameraPreset) {}
void UnavailableView::resetCamera() {}
QImage UnavailableView::renderImage() {
    return {};
}
QString UnavailableView::message() const {
    return label_->text();
}

} // namespace stewart::widgets
