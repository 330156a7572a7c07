#include "stewart/widgets/panels/design_panel.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace stewart::widgets {

namespace {

//! At most this many slider positions over the table's slider range, whatever its step.
constexpr int kMaxSliderPositions = 1000000;
//! The slider shows a window around the current value (the whole table range in a
//! dock's width is tens of millimetres per pixel). Its half-width is the largest of this fraction of the
//! value, ...
constexpr double kWindowFractionOfValue = 0.1;
//! ... this fraction of the table's slider range, ...
constexpr double kWindowFractionOfRange = 0.02;
//! ... and this many steps. A drag keeps the window; on release it centres on the new value.
constexpr int kWindowMinimumSteps = 10;

//! Decimals a spin box keeps: a typed value is stored as typed (down to 1e-9 of the display unit).
constexpr int kExactDecimals = 9;

//! A spin box that keeps kExactDecimals but shows the row's decimals, and up to three more when the value
//! has exactly that many ("150.0 mm", "151.2345 mm"); other values are shown rounded to the row's decimals.
//! Committing a shown, rounded text is no edit (DesignPanel::onSpinBoxChanged): displayed precision never
//! rounds a stored or a typed value.
class ExactSpinBox : public QDoubleSpinBox {
public:
    ExactSpinBox(int shownDecimals, QWidget* parent) : QDoubleSpinBox(parent), m_shown(shownDecimals) {
        setDecimals(kExactDecimals);
        // Typing is recorded as it happens: by the time valueChanged is emitted, Qt has already reformatted
        // the text (which clears the line edit's modified flag).
        connect(lineEdit(), &QLineEdit::textEdited, this, [this] { m_typed = true; });
    }
    [[nodiscard]] QString textFromValue(double value) const override {
        for (int d = m_shown; d <= m_shown + 3 && d <= kExactDecimals; ++d) {
            const QString text = locale().toString(value, 'f', d);
            if (std::abs(locale().toDouble(text) - value) <= 0.5 * std::pow(10.0, -kExactDecimals))
                return text;
        }
        return locale().toString(value, 'f', m_shown);
    }
    //! Show `decimals` (the row's unit changed).
    void setShownDecimals(int decimals) {
        m_shown = decimals;
        setValue(value()); // the text again
    }
    //! The user typed since the last call (typing, not arrows or setValue); resets the record.
    [[nodiscard]] bool takeTyped() { return std::exchange(m_typed, false); }
    //! Show "—" instead of a value (a row the design does not have); the caller blocks valueChanged.
    void setBlank(bool blank) {
        setSpecialValueText(blank ? QStringLiteral("—") : QString());
        if (blank)
            setValue(minimum()); // the special text is shown at the minimum
    }

private:
    int m_shown;
    bool m_typed = false;
};

//! The grid row of `widget` in `grid`.
int rowOf(QGridLayout* grid, QWidget* widget) {
    int row = 0, column = 0, rowSpan = 0, columnSpan = 0;
    grid->getItemPosition(grid->indexOf(widget), &row, &column, &rowSpan, &columnSpan);
    return row;
}

} // namespace

struct DesignPanel::Row {
    const ParameterSpec* spec = nullptr;
    QLabel* label = nullptr;
    QSlider* slider = nullptr;    //!< real and integer rows
    ExactSpinBox* spin = nullptr; //!< real and integer rows
    QCheckBox* check = nullptr;   //!< boolean rows
    QComboBox* combo = nullptr;   //!< choice rows
    QCheckBox* present = nullptr; //!< optional rows: the value is set (unchecked: absent, ideal)
    DisplayUnit unit;             //!< the row's display unit (DesignPanel::applyUnit)
    QString tip;                  //!< the row's tool tip without its unit
    double slider_step = 0.0;     //!< SI value per slider position
    quint64 gesture = 0;          //!< the drag in progress, 0 when none

    [[nodiscard]] double valueAt(int position) const { return spec->slider_minimum + position * slider_step; }
    [[nodiscard]] int positionOf(double value) const {
        const double p = std::round((value - spec->slider_minimum) / slider_step);
        return static_cast<int>(std::clamp(p, 0.0, static_cast<double>(positions)));
    }
    int positions = 1; //!< positions over the table's slider range; the slider shows a window of them

    //! Centre the slider's window on `value` [SI] and put the handle there.
    void centreOn(double value) {
        const double half = std::max({kWindowFractionOfValue * std::abs(value),
                                      kWindowFractionOfRange * (spec->slider_maximum - spec->slider_minimum),
                                      kWindowMinimumSteps * slider_step});
        const int centre = positionOf(value);
        const int halfPositions = std::max(1, static_cast<int>(std::lround(half / slider_step)));
        int low = std::max(0, centre - halfPositions);
        int high = std::min(positions, centre + halfPositions);
        // Keep the full width at either end of the range.
        if (high - low < 2 * halfPositions) {
            if (low == 0)
                high = std::min(positions, 2 * halfPositions);
            else
                low = std::max(0, positions - 2 * halfPositions);
        }
        slider->setRange(low, high);
        slider->setPageStep(std::max(1, (high - low) / 10));
        slider->setValue(centre);
    }
};

DesignPanel::DesignPanel(DesignDocument* document, QWidget* parent)
    : DesignPanel(document, Options{}, parent) {}

DesignPanel::DesignPanel(DesignDocument* document, Options options, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(options.units) {
    build(options);
    connect(m_document, &DesignDocument::designChanged, this, &DesignPanel::refresh);
    if (m_units != nullptr)
        connect(m_units, &DisplayUnits::changed, this, &DesignPanel::unitsChanged);
    refresh();
}

DesignPanel::~DesignPanel() {
    // QWidget's destructor closes a top-level panel after this object has stopped being a DesignPanel; the
    // focus leaving the name field then emits editingFinished, which must not reach the handler below
    // (UBSan: member access within an object that is no longer a DesignPanel).
    disconnect(m_name, nullptr, this, nullptr);
}

bool DesignPanel::isDynamicsGroup(std::string_view group) {
    return group == "Struts" || group == "Sensors" || group == "Control" || group == "Environment";
}

void DesignPanel::build(const Options& options) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4); // narrow margins: the dock fits beside the pose panel at 1000 px
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("designName"));
    m_name->setToolTip(tr("Name of the design, stored in the design file."));
    if (options.show_name) {
        auto* nameForm = new QFormLayout;
        nameForm->addRow(tr("Name"), m_name);
        layout->addLayout(nameForm);
    } else {
        m_name->hide();
    }
    connect(m_name, &QLineEdit::editingFinished, this, [this] { m_document->setName(m_name->text()); });

    // One group box per group of the parameter table, in the order groups first appear there.
    std::vector<std::pair<std::string_view, QGroupBox*>> groups;
    for (const ParameterSpec& spec : designParameters()) {
        if (options.groups && !options.groups(spec.group))
            continue;
        auto found =
            std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == spec.group; });
        if (found == groups.end()) {
            auto* box = new QGroupBox(tr(spec.group.data()), this);
            auto* boxGrid = new QGridLayout(box);
            boxGrid->setContentsMargins(6, 6, 6, 6);
            boxGrid->setColumnStretch(1, 1);
            layout->addWidget(box);
            found = groups.insert(groups.end(), {spec.group, box});
        }
        addRow(spec, found->second);
    }
    // Every row has the column of the "set" boxes of optional rows (empty for the others), so the sliders
    // end at the same x in every group.
    const int presentWidth = QCheckBox(this).sizeHint().width();
    for (const auto& r : m_rows) {
        if (r->present != nullptr) {
            r->present->setFixedWidth(presentWidth);
            continue;
        }
        auto* grid = static_cast<QGridLayout*>(r->label->parentWidget()->layout());
        auto* placeholder = new QWidget(r->label->parentWidget());
        placeholder->setFixedWidth(presentWidth);
        grid->addWidget(placeholder, grid->indexOf(r->label) >= 0 ? rowOf(grid, r->label) : 0, 3);
    }
    alignColumns();
    layout->addStretch(1);
}

void DesignPanel::addRow(const ParameterSpec& spec, QGroupBox* group) {
    auto* grid = static_cast<QGridLayout*>(group->layout());
    auto row = std::make_unique<Row>();
    row->spec = &spec;
    row->unit = displayUnit(spec, unitSystem());
    row->tip = toQString(spec.tooltip);
    const QString tip = QStringLiteral("%1\n%2 [%3]; design file: %4")
                            .arg(row->tip, toQString(spec.name), row->unit.symbol, toQString(spec.json_path));
    row->label = new QLabel(toQString(spec.label), group);
    row->label->setToolTip(tip);

    const int r = grid->rowCount();
    grid->addWidget(row->label, r, 0);
    Row* raw = row.get();
    if (spec.optional) {
        row->present = new QCheckBox(group);
        row->present->setObjectName(QStringLiteral("present_%1").arg(toQString(spec.name)));
        row->present->setToolTip(tr("Set: use the value. Clear: absent, which means %1.")
                                     .arg(spec.note.empty() ? tr("ideal") : toQString(spec.note)));
        grid->addWidget(row->present, r, 3);
        connect(raw->present, &QCheckBox::toggled, this,
                [this, raw](bool on) { onPresentToggled(*raw, on); });
    }
    if (spec.type == ParameterType::Boolean) {
        row->check = new QCheckBox(group);
        row->check->setObjectName(QStringLiteral("check_%1").arg(toQString(spec.name)));
        row->check->setToolTip(tip);
        grid->addWidget(row->check, r, 1, 1, 2);
        connect(raw->check, &QCheckBox::toggled, this, [this, raw](bool on) {
            if (auto problem = m_document->setParameter(*raw->spec, on ? 1.0 : 0.0))
                report(*problem);
        });
        m_rows.push_back(std::move(row));
        return;
    }
    if (spec.type == ParameterType::Choice) {
        row->combo = new QComboBox(group);
        row->combo->setObjectName(QStringLiteral("combo_%1").arg(toQString(spec.name)));
        row->combo->setToolTip(tip);
        for (std::string_view choice : spec.choices)
            row->combo->addItem(toQString(choice));
        grid->addWidget(row->combo, r, 1, 1, 2);
        connect(raw->combo, &QComboBox::currentIndexChanged, this, [this, raw](int index) {
            if (auto problem = m_document->setParameter(*raw->spec, static_cast<double>(index)))
                report(*problem);
        });
        m_rows.push_back(std::move(row));
        return;
    }
    addSliderControls(*row, grid, r, tip);
    m_rows.push_back(std::move(row));
}

void DesignPanel::addSliderControls(Row& row, QGridLayout* grid, int r, const QString& tip) {
    const ParameterSpec& spec = *row.spec;
    QWidget* group = row.label->parentWidget();
    Row* raw = &row;
    const double span = spec.slider_maximum - spec.slider_minimum;
    const int positions = std::clamp(static_cast<int>(std::lround(span / spec.step)), 1, kMaxSliderPositions);
    row.slider_step = span / positions;
    row.positions = positions;
    row.slider = new QSlider(Qt::Horizontal, group);
    row.slider->setObjectName(QStringLiteral("slider_%1").arg(toQString(spec.name)));
    row.slider->setRange(0, positions);
    row.slider->setToolTip(tip);
    row.slider->setMinimumWidth(60);

    row.spin = new ExactSpinBox(spec.type == ParameterType::Integer ? 0 : row.unit.decimals, group);
    row.spin->setObjectName(QStringLiteral("spin_%1").arg(toQString(spec.name)));
    row.spin->setKeyboardTracking(false);
    row.spin->setAccelerated(true);
    row.spin->setAlignment(Qt::AlignRight);
    applyUnit(row);

    grid->addWidget(row.slider, r, 1);
    grid->addWidget(row.spin, r, 2);

    connect(raw->slider, &QSlider::sliderPressed, this,
            [this, raw] { raw->gesture = m_document->newGesture(); });
    connect(raw->slider, &QSlider::sliderReleased, this, [this, raw] {
        raw->gesture = 0;
        refresh(); // centre the window on where the drag ended
    });
    connect(raw->slider, &QSlider::valueChanged, this, [this, raw](int p) { onSliderChanged(*raw, p); });
    connect(raw->spin, &QDoubleSpinBox::valueChanged, this,
            [this, raw](double v) { onSpinBoxChanged(*raw, v); });
}

void DesignPanel::alignColumns() {
    // The same label and spin-box widths in every group box, so the slider columns line up. A spin box is
    // as wide as values up to ten times its slider range need, not its whole valid range: the products of
    // inertia accept ±1000 kg·m² (what a file may hold), whose text widened every row and the Design dock
    // past a 1000 px window. Such a value is still accepted; its text scrolls inside the box.
    int labelWidth = 0;
    int spinWidth = 0;
    for (const auto& r : m_rows) {
        labelWidth = std::max(labelWidth, r->label->sizeHint().width());
        if (r->spin == nullptr)
            continue;
        const double reach = 10.0 *
                             std::max(std::abs(r->spec->slider_minimum), std::abs(r->spec->slider_maximum)) *
                             r->unit.scale;
        ExactSpinBox probe(r->spec->type == ParameterType::Integer ? 0 : r->unit.decimals, r->spin);
        probe.setRange(std::max(r->spin->minimum(), -reach), std::min(r->spin->maximum(), reach));
        probe.setSuffix(r->spin->suffix());
        spinWidth = std::max(spinWidth, probe.sizeHint().width());
    }
    for (const auto& r : m_rows) {
        r->label->setFixedWidth(labelWidth);
        if (r->spin != nullptr)
            r->spin->setFixedWidth(spinWidth);
    }
}

UnitSystem DesignPanel::unitSystem() const {
    return m_units != nullptr ? m_units->system() : UnitSystem::Engineering;
}

void DesignPanel::applyUnit(Row& row) {
    const ParameterSpec& spec = *row.spec;
    row.unit = displayUnit(spec, unitSystem());
    const DisplayUnit& unit = row.unit;
    const QString tip = QStringLiteral("%1\n%2 [%3]; design file: %4")
                            .arg(row.tip, toQString(spec.name), unit.symbol, toQString(spec.json_path));
    row.label->setToolTip(tip);
    for (QWidget* control : {static_cast<QWidget*>(row.slider), static_cast<QWidget*>(row.check),
                             static_cast<QWidget*>(row.combo)})
        if (control != nullptr)
            control->setToolTip(tip);
    if (row.spin == nullptr)
        return;
    const QSignalBlocker block(row.spin);
    row.spin->setShownDecimals(spec.type == ParameterType::Integer ? 0 : unit.decimals);
    const double resolution = std::pow(10.0, -unit.decimals);
    const double lowest = spec.minimum * unit.scale + (spec.minimum_exclusive ? resolution : 0.0);
    const double highest =
        std::isfinite(spec.maximum) ? spec.maximum * unit.scale : 10.0 * spec.slider_maximum * unit.scale;
    row.spin->setRange(std::min(lowest, highest), highest);
    row.spin->setSingleStep(spec.step * unit.scale);
    row.spin->setSuffix(QStringLiteral(" ") + unit.symbol);
    row.spin->setToolTip(tip);
}

void DesignPanel::unitsChanged() {
    for (const auto& r : m_rows)
        applyUnit(*r);
    alignColumns();
    refresh(); // the values in the new units
}

DesignPanel::Row* DesignPanel::row(std::string_view name) const {
    for (const auto& r : m_rows)
        if (r->spec->name == name)
            return r.get();
    return nullptr;
}

QSlider* DesignPanel::slider(std::string_view name) const {
    const Row* r = row(name);
    return r != nullptr ? r->slider : nullptr;
}

QDoubleSpinBox* DesignPanel::spinBox(std::string_view name) const {
    const Row* r = row(name);
    return r != nullptr ? r->spin : nullptr;
}

QCheckBox* DesignPanel::checkBox(std::string_view name) const {
    const Row* r = row(name);
    return r != nullptr ? r->check : nullptr;
}

QComboBox* DesignPanel::comboBox(std::string_view name) const {
    const Row* r = row(name);
    return r != nullptr ? r->combo : nullptr;
}

QCheckBox* DesignPanel::presentBox(std::string_view name) const {
    const Row* r = row(name);
    return r != nullptr ? r->present : nullptr;
}

void DesignPanel::report(const Problem& problem) {
    emit problemReported(QString::fromStdString(formatProblem(problem)));
    refresh();
}

void DesignPanel::onPresentToggled(Row& row, bool on) {
    if (on == isPresent(*row.spec, m_document->design()))
        return;
    if (!on) {
        m_document->clearParameter(*row.spec);
        return;
    }
    // Set: the value shown (the table's default while it was absent).
    if (auto problem = m_document->setParameter(*row.spec, row.spec->get(m_document->design())))
        report(*problem);
}

double DesignPanel::sliderValue(std::string_view name, int position) const {
    const Row* r = row(name);
    return r != nullptr ? r->valueAt(position) : 0.0;
}

void DesignPanel::onSliderChanged(Row& row, int position) {
    const quint64 gesture = row.slider->isSliderDown() ? row.gesture : 0;
    if (auto problem = m_document->setParameter(*row.spec, row.valueAt(position), gesture)) {
        emit problemReported(QString::fromStdString(formatProblem(*problem)));
        refresh();
    }
}

void DesignPanel::onSpinBoxChanged(Row& row, double shown) {
    // The text of the stored value, committed unchanged (focus left, Enter), is not an edit.
    const double stored = row.spec->get(m_document->design()) * row.unit.scale;
    if (!row.spin->takeTyped() && row.spin->textFromValue(shown) == row.spin->textFromValue(stored))
        return;
    if (auto problem = m_document->setParameter(*row.spec, shown / row.unit.scale)) {
        emit problemReported(QString::fromStdString(formatProblem(*problem)));
        refresh();
    }
}

void DesignPanel::refresh() {
    const Design& design = m_document->design();
    const bool symmetric = design.kind == GeometryKind::Symmetric;
    if (!m_name->hasFocus()) {
        const QSignalBlocker block(m_name);
        m_name->setText(QString::fromStdString(design.name));
    }
    for (const auto& r : m_rows) {
        const double value = r->spec->get(design);
        const bool present = isPresent(*r->spec, design);
        if (r->present != nullptr) {
            const QSignalBlocker block(r->present);
            r->present->setChecked(present);
        }
        if (r->check != nullptr) {
            const QSignalBlocker block(r->check);
            r->check->setChecked(value != 0.0);
        }
        if (r->combo != nullptr) {
            const QSignalBlocker block(r->combo);
            r->combo->setCurrentIndex(static_cast<int>(value));
        }
        // A general design has no r_b, r_a, α_b, α_a (its joints are set one by one, Joints tab): its
        // symmetric-only rows show "—", not the values a symmetric design it once was had.
        const bool enabled = symmetric || !r->spec->symmetric_only;
        if (r->slider != nullptr) {
            const QSignalBlocker blockSlider(r->slider);
            const QSignalBlocker blockSpin(r->spin);
            if (!r->slider->isSliderDown()) // a drag keeps its window
                r->centreOn(value);
            else
                r->slider->setValue(r->positionOf(value));
            r->spin->setBlank(!enabled);
            if (enabled)
                r->spin->setValue(value * r->unit.scale);
            r->spin->setToolTip(enabled ? r->label->toolTip()
                                        : tr("A general design has no %1: its joints are set one by one "
                                             "(Joints tab).")
                                              .arg(toQString(r->spec->label)));
        }
        r->label->setEnabled(enabled);
        for (QWidget* control : {static_cast<QWidget*>(r->slider), static_cast<QWidget*>(r->spin),
                                 static_cast<QWidget*>(r->check), static_cast<QWidget*>(r->combo)})
            if (control != nullptr)
                control->setEnabled(enabled && present);
    }
}

} // namespace stewart::widgets
