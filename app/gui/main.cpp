// stewart-designer: the GUI. Everything is in the widgets library (stewart/widgets/window/application.h).
#include "stewart/widgets/window/application.h"

int main(int argc, char** argv) {
    return stewart::widgets::runStewartDesigner(argc, argv);
}
