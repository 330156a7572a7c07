#pragma once
//! Live readouts of the current pose, all computed by the core (the document's evaluation): leg lengths with
//! the stroke used, joint angles, |det J'|, condition_number_2 and condition_number_frobenius (named as
//! such), the singular values of J', reachability and every violated limit. A value that does not exist at a
//! singular pose is said to be missing; nothing shows "nan" or "inf".

#include "stewart/widgets/document/design_document.h"

#include "stewart/support/units.h"

#include <QWidget>

#include <array>

class QGroupBox;
class QLabel;

namespace stewart::widgets {

class DisplayUnits;
class StrokeBar;

class ReadoutsPanel : public QWidget {
    Q_OBJECT
public:
    //! Readouts of `document` in `units` (formatted again when they change).
    ReadoutsPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);

    //! Text of the readouts, for tests and the status bar.
    [[nodiscard]] QString legLengthText(int leg) const;
    [[nodiscard]] QString detText() const;
    [[nodiscard]] QString conditionNumber2Text() const;
    [[nodiscard]] QString conditionNumberFrobeniusText() const;
    [[nodiscard]] QString singularValuesText() const;
    [[nodiscard]] QString reachabilityText() const;
    [[nodiscard]] QString violationsText() const;
    [[nodiscard]] double strokeShown(int leg) const;

    //! How the panel formats the core's numbers (shared with the tests so they compare like with like).
    static QString formatLegLength(double metres, UnitSystem system);
    static QString formatJointAngle(double radians, UnitSystem system);
    static QString formatDet(double det);
    static QString formatConditionNumber(const std::optional<double>& kappa);
    static QString formatSingularValues(const Vector6& sigma);

public slots:
    //! Show the document's current evaluation.
    void refresh();

private:
    //! One row per leg: length, stroke, joint angles.
    QGroupBox* buildLegsGroup();

    DesignDocument* m_document;
    const DisplayUnits& m_units;
    QLabel* m_pose = nullptr;
    std::array<QLabel*, 6> m_lengths{};
    std::array<StrokeBar*, 6> m_strokes{};
    std::array<QLabel*, 6> m_baseAngles{};
    std::array<QLabel*, 6> m_platformAngles{};
    QLabel* m_det = nullptr;
    QLabel* m_kappa2 = nullptr;
    QLabel* m_kappaF = nullptr;
    QLabel* m_sigma = nullptr;
    QLabel* m_singular = nullptr;
    QLabel* m_reachable = nullptr;
    QLabel* m_violations = nullptr;
};

} // namespace stewart::widgets
