#pragma once
//! The design panel: a slider and a spin box for every row of the core's parameter table, grouped by the
//! section of the design file the row lives in. A new table row appears here without code changes.
//! Values are shown in the row's display unit and set through DesignDocument::setParameter (SI). A slider
//! drag is one undo step.
//!
//! Row types: a real or integer row is a slider and a spin box; a boolean row a check box; a choice row a
//! combo box of the choice names. An optional row ("absent = ideal") has a check box "set" before it: clear
//! it and the value is removed from the design (DesignDocument::clearParameter), the controls show "ideal".
//! `Options::groups` picks the groups shown: the Design dock shows all but the dynamics groups, which the
//! Dynamics dock shows (isDynamicsGroup).

#include "stewart/widgets/document/design_document.h"

#include "stewart/support/units.h"

#include <QWidget>

#include <functional>
#include <memory>
#include <string_view>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QSlider;

namespace stewart::widgets {

class DisplayUnits;

class DesignPanel : public QWidget {
    Q_OBJECT
public:
    struct Options {
        //! The parameter-table groups to show; empty: all.
        std::function<bool(std::string_view group)> groups;
        bool show_name = true; //!< the design's name field on top
        //! The units values are shown in (the rows relabel when they change); null: engineering units.
        const DisplayUnits* units = nullptr;
    };
    explicit DesignPanel(DesignDocument* document, QWidget* parent = nullptr);
    DesignPanel(DesignDocument* document, Options options, QWidget* parent = nullptr);
    ~DesignPanel() override;

    //! The groups of the strut, sensor, controller and environment values (the Dynamics dock's).
    static bool isDynamicsGroup(std::string_view group);

    //! The slider / spin box of parameter `name` (the table's name), or nullptr.
    [[nodiscard]] QSlider* slider(std::string_view name) const;
    [[nodiscard]] QDoubleSpinBox* spinBox(std::string_view name) const;
    //! The check box of a boolean row, the combo box of a choice row, the "set" box of an optional row.
    [[nodiscard]] QCheckBox* checkBox(std::string_view name) const;
    [[nodiscard]] QComboBox* comboBox(std::string_view name) const;
    [[nodiscard]] QCheckBox* presentBox(std::string_view name) const;
    //! SI value of slider position `position` of parameter `name`.
    [[nodiscard]] double sliderValue(std::string_view name, int position) const;

signals:
    //! An edit was refused; `message` says why (for the status bar).
    void problemReported(const QString& message);

private:
    struct Row;
    Row* row(std::string_view name) const;
    void build(const Options& options);
    //! The label and controls of `spec` in `group`'s grid.
    void addRow(const ParameterSpec& spec, QGroupBox* group);
    //! A real or integer row's slider and spin box, in grid row `r`.
    void addSliderControls(Row& row, QGridLayout* grid, int r, const QString& tip);
    //! Row `row`'s spin box in its unit (decimals, range, step, suffix) and the tool tips that name it.
    void applyUnit(Row& row);
    //! The same label and spin-box widths in every group box, so the slider columns line up.
    void alignColumns();
    void unitsChanged();
    [[nodiscard]] UnitSystem unitSystem() const;
    void refresh();
    void onSliderChanged(Row& row, int position);
    void onSpinBoxChanged(Row& row, double shown);
    void onPresentToggled(Row& row, bool on);
    void report(const Problem& problem);

    DesignDocument* m_document;
    const DisplayUnits* m_units = nullptr;
    QLineEdit* m_name = nullptr;
    std::vector<std::unique_ptr<Row>> m_rows;
};

} // namespace stewart::widgets
