#pragma once
//! The heat-map plot: the map on show of a HeatmapController in the viridis colour map, with axes in
//! engineering units, a labelled colour bar, unreachable cells in grey with one hatch per reason (and a
//! legend of the reasons present, with their share of the cells), the current pose or design as a crosshair,
//! and a tooltip naming the cell's coordinates, value and reasons. A click on a cell emits cellClicked; the
//! panel moves the document there.
//!
//! Cells fill the plot exactly: cell (column, row) spans [column, column + 1) / columns of its width, row 0
//! at the bottom (y increases upwards). While a map is being refined, cells not yet computed show the cell of
//! the finished lattice that stands for them (MapResult::previewCell).

#include "stewart/widgets/heatmap/controller.h"
#include "stewart/widgets/panels/format.h"

#include <QImage>
#include <QStringList>
#include <QWidget>

#include <optional>

namespace stewart::widgets {

class HeatmapView : public QWidget {
    Q_OBJECT
public:
    explicit HeatmapView(HeatmapController* controller, QWidget* parent = nullptr);

    [[nodiscard]] QSize sizeHint() const override { return {760, 600}; }
    [[nodiscard]] QSize minimumSizeHint() const override { return {320, 280}; }

    //! The area the cells fill, in widget coordinates (empty without a map).
    [[nodiscard]] QRectF plotRect() const;
    //! Centre of cell (column, row) of the map on show, in widget coordinates.
    [[nodiscard]] QPointF cellCentre(int column, int row) const;
    //! The cell (x = column, y = row) under `point`, or nullopt outside the plot or without a map.
    [[nodiscard]] std::optional<QPoint> cellAt(QPointF point) const;
    //! What the tooltip says at `point`; empty outside the plot.
    [[nodiscard]] QString toolTipAt(QPointF point) const;
    //! The coordinates, value and reasons of a cell, on one line or several.
    [[nodiscard]] QString cellText(int column, int row, bool multiline) const;

    //! Range of the colour bar [SI]: the finite values of the reachable cells on show (of all cells when
    //! none is reachable); nullopt when no value exists.
    [[nodiscard]] std::optional<std::pair<double, double>> colourRange() const { return m_range; }
    //! The texts drawn around the plot, for tests: colour-bar ticks and title, legend entries, status.
    [[nodiscard]] QStringList colourBarLabels() const;
    [[nodiscard]] QStringList legendLabels() const;
    [[nodiscard]] QString statusText() const;
    [[nodiscard]] QString titleText() const;
    [[nodiscard]] QString subtitleText() const;

    //! The unit system of the texts this view formats itself (the fixed pose in the subtitle); repaints.
    void setUnitSystem(UnitSystem system);
    [[nodiscard]] UnitSystem unitSystem() const { return m_system; }

    //! A tick of an axis or of the colour bar.
    struct Tick {
        double value; //!< [display unit]
        QString label;
    };
    //! At most `count` ticks of [lo, hi] [display unit] (1-2-5 steps, support/ticks.h), labelled with the
    //! step's decimals.
    static std::vector<Tick> labelledTicks(double lo, double hi, int count);

signals:
    void cellClicked(int column, int row);
    //! The cell under the mouse, (-1, -1) when it leaves the plot.
    void cellHovered(int column, int row);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    bool event(QEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    struct Layout {
        QRectF plot;
        QRectF bar;
        QRectF legend;
        double figureLeft = 0;  //!< left edge of the y-axis title
        double figureRight = 0; //!< right edge of the colour-bar title
        double titleBaseline = 0;
        double subtitleBaseline = 0;
    };
    struct LegendEntry {
        int reason; //!< a workspace::Reason, 0 = reachable, -1 = the current-point marker
        QString text;
    };

    void refreshMap();
    void updateLegend();
    void rebuildImage();
    [[nodiscard]] Layout computeLayout() const;
    [[nodiscard]] std::vector<Tick> axisTicks(const workspace::MapAxis& axis, double pixels) const;
    [[nodiscard]] std::vector<Tick> colourTicks(double pixels) const;
    [[nodiscard]] DisplayUnit shownMetricUnit() const;
    [[nodiscard]] QString colourBarTitle() const;
    [[nodiscard]] std::optional<QPointF> currentPointPosition(const QRectF& plot) const;
    void drawAxes(QPainter& painter, const Layout& layout) const;
    void drawColourBar(QPainter& painter, const Layout& layout) const;
    void drawLegend(QPainter& painter, const Layout& layout) const;
    void drawCrosshair(QPainter& painter, const QRectF& plot) const;

    HeatmapController* m_controller;
    UnitSystem m_system = UnitSystem::Engineering;
    std::shared_ptr<const workspace::MapResult> m_result; // what the image shows
    int m_stride = 0;                                     // its finished lattice when the image was made
    std::optional<std::pair<double, double>> m_range;
    std::vector<LegendEntry> m_legend;
    QImage m_image; // the cells, at the plot's device pixels
    QRectF m_imageRect;
    std::optional<QPoint> m_hover;
    std::optional<QPoint> m_pressed;
};

} // namespace stewart::widgets
