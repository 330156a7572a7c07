#pragma once
//! The view shown when VTK cannot render (no X display): a label saying why; the rest of the app works.

#include "stewart/widgets/render/platform_view.h"

class QLabel;

namespace stewart::widgets {

class UnavailableView final : public PlatformView {
    Q_OBJECT
public:
    //! `reason` is appended to "3D view unavailable: " (e.g. "no X display (DISPLAY is not set)").
    UnavailableView(const QString& reason, QWidget* parent);

    void showState(const Design& design, const LegState& legs, const std::array<bool, 6>& violated) override;
    void setCameraPreset(CameraPreset preset) override;
    void resetCamera() override;
    QImage renderImage() override;
    [[nodiscard]] RenderMode renderMode() const override { return RenderMode::Unavailable; }
    //! As small as a 3D view may be (its text wraps): the docks around it get their widths first, as they do
    //! around a 3D view, which asks for no size.
    [[nodiscard]] QSize sizeHint() const override { return minimumSizeHint(); }

    //! The text shown.
    [[nodiscard]] QString message() const;

private:
    QLabel* label_ = nullptr;
};

} // namespace stewart::widgets
