#pragma once
//! The Dynamics dock's plots (Qt Charts) and their export: pose against reference, leg-length errors,
//! actuator forces with the ±force_max lines, the Bode magnitude with the required bandwidth, and the modes
//! table with each open-loop mode's shape, as tabs; ticks at 1-2-5 values (support/ticks.h); a time cursor
//! that follows the replay. show() draws a run in a unit system; drawing again in another system relabels the
//! axes and rescales the series without computing anything.

#include "stewart/support/units.h"
#include "stewart/widgets/dynamics/dynamics_controller.h"
#include "stewart/widgets/panels/format.h"

#include <QList>
#include <QPointF>
#include <QSize>
#include <QString>
#include <QTabWidget>

#include <array>

class QAbstractAxis;
class QChart;
class QChartView;
class QIODevice;
class QLineSeries;
class QTableWidget;
class QTimer;
class QValueAxis;

namespace stewart::widgets {

class DynamicsPlots : public QTabWidget {
    Q_OBJECT
public:
    //! Tabs: 0 pose, 1 leg-length errors, 2 actuator forces, 3 Bode, 4 the modes table.
    enum Tab { PoseTab = 0, ErrorTab = 1, ForceTab = 2, BodeTab = 3, ModesTab = 4 };
    static constexpr int kChartCount = 4;
    //! The modes table's first shape column: mode, frequency, damping ratio, then x y z [m] rx ry rz [rad]
    //! of each open-loop mode's shape (dynamics::Modes::shapes, largest |component| 1).
    static constexpr int kModeShapeColumn = 3;

    explicit DynamicsPlots(QWidget* parent = nullptr);
    ~DynamicsPlots() override;

    //! The chart of tab `index` (0..3), or nullptr.
    [[nodiscard]] QChartView* chartView(int index) const;
    [[nodiscard]] QTableWidget* modesTable() const { return m_modes; }

    //! Draw `run` (nullptr: empty charts) in `system`'s units; titles say "(stale)" when `stale`. The
    //! series are attached one per event-loop turn; `drawn` follows the last.
    void show(const DynamicsRun* run, bool stale, UnitSystem system);

    //! Write plot `index` to `path` (DynamicsPanel::exportPlot says how). Empty, or the reason it failed.
    QString exportPlot(int index, const QString& path, bool overwrite, QSize size, double scale) const;

public slots:
    //! A vertical line at run time `time` [s] across the pose, leg-error and force plots (the replay's
    //! sample); shown until hideTimeCursor or the next show().
    void showTimeCursor(double time);
    void hideTimeCursor();

signals:
    //! Every series of the last show() is attached to its chart.
    void drawn();

private:
    //! Qt Charts lays a series of 2000 points out in ~10 ms: a run's series are added to their charts one per
    //! event-loop turn (m_plotTimer), so the GUI thread never blocks for all of them at once.
    struct PendingSeries {
        QChart* chart;
        QLineSeries* series; //!< owned here until attached
        QAbstractAxis* x;
        QAbstractAxis* y;
    };
    //! A plotted data series at full resolution, in the plot's units (the chart draws it decimated).
    struct PlotData {
        QString name;
        QList<QPointF> points;
    };

    static void attachPending(const PendingSeries& pending);
    void attachAll() const;
    void addPendingSeries();
    void dropPendingSeries();
    //! Kept at full resolution for the CSV export, drawn decimated.
    void plot(int index, QLineSeries* series, QList<QPointF> points);
    void showModes(const DynamicsRun* run);
    //! Shape component `component` (0..5, x..rz) of the open-loop mode in table row `row`, shaded by size.
    void setShapeCell(int row, int component, double value);
    void plotPose(const DynamicsRun& run, UnitSystem system);
    //! One series per leg of `field` (leg errors or forces) with ±`limit` lines when limit > 0.
    template <class Field>
    void plotLegs(int index, const control::SimulationResult& s, const QString& title,
                  const DisplayUnit& unit, Field field, double limit);
    void plotBode(const DynamicsRun& run);
    //! The time cursor of chart `index` on its axes, hidden, attached with the chart's series.
    void addTimeCursor(int index, QValueAxis* time, QValueAxis* value);
    void writeCsv(int index, QIODevice& file) const;

    QTableWidget* m_modes = nullptr;
    //! Series not yet attached to their chart (exportPlot attaches them all first, hence mutable).
    mutable QList<PendingSeries> m_pendingSeries;
    QTimer* m_plotTimer = nullptr;
    std::array<QList<PlotData>, kChartCount> m_plotData; //!< per chart: its data series, every sample
    //! The time cursor of the pose, leg-error and force charts (owned by the chart, or pending).
    struct Cursor {
        QLineSeries* line = nullptr;
        QValueAxis* value = nullptr; //!< the cursor spans its range
    };
    std::array<Cursor, 3> m_cursors{};
};

} // namespace stewart::widgets
