#pragma once
//! The workspace heat-map panel: choose the metric, the two axes (any two of x y z rx ry rz or of the
//! parameter table's design parameters), their ranges in engineering units, the resolution and, for design
//! axes, the pose; the map (HeatmapView) recomputes live on every document change without blocking; a
//! progress bar with Cancel shows while a large map is computed; a click on a cell moves the platform (or the
//! design) there as one undo step; the map exports to PNG (the plot with its colour bar and legend) and CSV
//! (the CLI's format).
//!
//! MainWindow shows it as the dock "Workspace map" beside the readouts. Elsewhere, one line:
//!     QDockWidget* dock = addHeatmapDock(window, document, units, viewMenu);
//! or by hand (a scroll area keeps the panel's minimum size from widening the window):
//!     auto* dock = new QDockWidget(tr("Workspace map"), this);
//!     auto* scroll = new QScrollArea(dock); scroll->setWidgetResizable(true);
//!     scroll->setWidget(new HeatmapPanel(document, units)); dock->setWidget(scroll); addDockWidget(area,
//!     dock);
//! A unit switch (DisplayUnits::changed) relabels the ranges and the map without computing it again.

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/heatmap/controller.h"

#include <QSettings>
#include <QWidget>

#include <array>

class QAction;
class QCheckBox;
class QComboBox;
class QLayout;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QMainWindow;
class QMenu;
class QProgressBar;
class QPushButton;
class QTimer;
class QToolButton;

namespace stewart::widgets {

class DisplayUnits;
class HeatmapView;

class HeatmapPanel : public QWidget {
    Q_OBJECT
public:
    //! Resolutions offered (square maps; the controller accepts any count up to kMaxMapAxisCount).
    static constexpr std::array<int, 8> kResolutions{16, 32, 64, 128, 256, 512, 1024, 2048};
    //! A computation running longer than this shows the progress bar [ms].
    static constexpr int kProgressDelayMs = 150;

    //! `units` (which must outlive the panel) says the unit system; its `changed` relabels the panel.
    HeatmapPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);

    [[nodiscard]] HeatmapController* controller() const { return m_controller; }

    //! Remember the map settings (metric, axes with their ranges, cells, pose choice, Live) in `settings`
    //! under `heatmap/`, and restore them; a stored value that is no longer valid (an axis renamed, a range
    //! out of bounds) is ignored and the default kept.
    void saveSettings(QSettings& settings) const;
    void restoreSettings(const QSettings& settings);
    [[nodiscard]] HeatmapView* view() const { return m_view; }
    [[nodiscard]] QComboBox* metricBox() const { return m_metric; }
    [[nodiscard]] QComboBox* axisBox(Qt::Orientation axis) const {
        return axis == Qt::Horizontal ? m_x.box : m_y.box;
    }
    [[nodiscard]] QDoubleSpinBox* minimumBox(Qt::Orientation axis) const {
        return axis == Qt::Horizontal ? m_x.minimum : m_y.minimum;
    }
    [[nodiscard]] QDoubleSpinBox* maximumBox(Qt::Orientation axis) const {
        return axis == Qt::Horizontal ? m_x.maximum : m_y.maximum;
    }
    [[nodiscard]] QComboBox* resolutionBox() const { return m_resolution; }
    [[nodiscard]] QComboBox* poseBox() const { return m_pose; }
    [[nodiscard]] QProgressBar* progressBar() const { return m_progress; }
    [[nodiscard]] QPushButton* cancelButton() const { return m_cancel; }
    //! The line under the map: the cell under the mouse, the progress or the last problem.
    [[nodiscard]] QString messageText() const;

    //! Size of an exported image unless chosen otherwise [logical px]; wide enough for the full titles.
    static constexpr QSize kExportSize{1600, 1200};
    //! The map as exported: the plot with its axes, colour bar, legend and full titles. `size` in logical
    //! pixels (empty: the view's own size), `scale` pixels per logical pixel (2 gives a 2× image of the same
    //! layout, for print). An export larger than 800 × 600 is the view laid out at that size drawn larger
    //! (by max(1, min(w / 800, h / 600))): its text, lines and gaps grow with it, 20 px text at 1600 × 1200.
    [[nodiscard]] QImage renderImage(QSize size = {}, double scale = 1.0) const;
    //! Write renderImage(size, scale) as PNG to `path`, atomically; refused when `path` exists and
    //! !overwrite.
    Problems exportPng(const QString& path, bool overwrite = true, QSize size = {}, double scale = 1.0) const;
    //! Write the complete map as CSV (HeatmapController::exportCsv).
    Problems exportCsv(const QString& path, bool overwrite = true) const;
    //! Write the map as exported (renderImage's layout at `size` logical pixels, empty: kExportSize) as SVG
    //! to `path`, atomically: axes, ticks, titles, colour bar and legend as vector paths and text, the map's
    //! cells as one embedded PNG image (one pixel per cell drawn scaled, so a 2048² map stays a few MB), the
    //! legend's patterned swatches as small ones; one logical pixel is one SVG user unit at 96 dpi. Refused
    //! when `path` exists and !overwrite.
    Problems exportSvg(const QString& path, bool overwrite = true, QSize size = {}) const;

public slots:
    //! Ask for a file name, then export (these open dialogs; tests call exportPng/exportCsv).
    void exportPngInteractively();
    void exportCsvInteractively();
    void exportSvgInteractively();
    //! Centre both axis ranges on the current pose or design, keeping their spans.
    void centreOnCurrent();

signals:
    //! A problem to show (an export that failed, a click on a cell that cannot be reached).
    void problemReported(const QString& message);

protected:
    //! While hidden (a closed or tabbed-away dock) the map does not follow the document; shown again, it
    //! catches up with one computation.
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct AxisRow {
        QComboBox* box = nullptr;
        QDoubleSpinBox* minimum = nullptr;
        QDoubleSpinBox* maximum = nullptr;
    };
    void buildChoices();
    void buildAxisRow(AxisRow& row, const QString& objectPrefix);
    void buildActions();
    void buildExportMenu();
    QLayout* layoutControls();
    QLayout* buildStatusRow();
    void connectControls();
    void connectController();
    void fillAxisBoxes();
    void syncControls();
    void axisChosen(Qt::Orientation which);
    void rangeEdited(Qt::Orientation which);
    void updateProgress();
    void updateMessage();
    void report(const Problems& problems, const QString& what);
    [[nodiscard]] QString suggestedFileName(const QString& suffix) const;

    DesignDocument* m_document;
    const DisplayUnits* m_units;
    HeatmapController* m_controller;
    HeatmapView* m_view = nullptr;
    QComboBox* m_metric = nullptr;
    QComboBox* m_resolution = nullptr;
    QComboBox* m_pose = nullptr;
    QLabel* m_poseLabel = nullptr;
    AxisRow m_x;
    AxisRow m_y;
    QCheckBox* m_live = nullptr;
    QToolButton* m_compute = nullptr;
    QToolButton* m_centre = nullptr;
    QToolButton* m_export = nullptr;
    QAction* m_exportPng = nullptr;
    QAction* m_exportCsv = nullptr;
    QAction* m_exportSvg = nullptr;
    QLabel* m_message = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancel = nullptr;
    QTimer* m_progressTimer = nullptr;
    QString m_messageText; // m_message shows it elided
    QString m_hoverText;
    QString m_problemText;
};

//! Put a HeatmapPanel for `document` in a dock "Workspace map" (object name "heatmapDock", the panel in a
//! scroll area so that it never widens the window) in `area` of `window`, and its show/hide action in
//! `viewMenu` (when given). Returns the dock; `dock->findChild<HeatmapPanel*>()` is the panel.
QDockWidget* addHeatmapDock(QMainWindow* window, DesignDocument* document, const DisplayUnits& units,
                            QMenu* viewMenu = nullptr, Qt::DockWidgetArea area = Qt::RightDockWidgetArea);

} // namespace stewart::widgets
