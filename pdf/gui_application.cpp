#include "gui_application.h"

#include <cstdio>

namespace stewart::report::detail {

PdfApplication::PdfApplication() {
    if (QCoreApplication::instance() == nullptr) {
        static int argc = 3;
        static char name[] = "stewart-report", option[] = "-platform", platform[] = "offscreen";
        static char* argv[] = {name, option, platform, nullptr};
        // A command-line program has no session: Qt's note that XDG_RUNTIME_DIR is unset is not for its user.
        const QtMessageHandler previous =
            qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString& message) {
                if (!message.contains(QLatin1String("XDG_RUNTIME_DIR")))
                    std::fprintf(stderr, "%s\n", qPrintable(message));
            });
        own_ = std::make_unique<QGuiApplication>(argc, argv);
        qInstallMessageHandler(previous);
    } else if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        problems_.push_back(Problem{"", "",
                                    "writing PDF needs a QGuiApplication (fonts); this program runs a "
                                    "QCoreApplication"});
    }
}

} // namespace stewart::report::detail
