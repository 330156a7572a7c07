#pragma once
//! What every PDF writer of this library needs first: a QGuiApplication (fonts). A program that has one (the
//! GUI, a test) keeps it; a program without one (stewart-cli) gets one on Qt's offscreen platform for the
//! call, so no X server is needed.
#include "stewart/support/problems.h"

#include <QGuiApplication>

#include <memory>

namespace stewart::report::detail {

//! Holds the QGuiApplication made for one call, if one had to be made.
class PdfApplication {
public:
    PdfApplication();
    //! A problem when the running application is a QCoreApplication (no fonts without Qt Gui).
    const Problems& problems() const { return problems_; }

private:
    std::unique_ptr<QGuiApplication> own_;
    Problems problems_;
};

} // namespace stewart::report::detail
