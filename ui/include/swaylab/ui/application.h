#pragma once
// The workstation's QApplication: an exception that escapes an event handler or a slot (a registry
// server that went down between two clicks, say) is said in the main window's status bar and in a
// message box, instead of ending the program; what the user was doing is not carried out.
#include <QApplication>

namespace swaylab {

class Application : public QApplication {
  public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override;
};

}  // namespace swaylab
