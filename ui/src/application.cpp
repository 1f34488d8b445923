#include "swaylab/ui/application.h"

#include <QMessageBox>
#include <QPointer>
#include <cstdio>
#include <exception>

#include "swaylab/ui/main_window.h"

namespace swaylab {

bool Application::notify(QObject* receiver, QEvent* event) {
    try {
        return QApplication::notify(receiver, event);
    } catch (const std::exception& e) {
        const QString what = QString::fromStdString(e.what());
        std::fprintf(stderr, "swaylab: %s\n", what.toLocal8Bit().constData());
        for (QWidget* w : topLevelWidgets())
            if (auto* mw = qobject_cast<MainWindow*>(w)) {
                mw->showMessage(MainWindow::tr("Not done: %1").arg(what), 20000);
                // One box at a time: a server that is down fails every click until it is back.
                static QPointer<QMessageBox> box;
                if (!box) {
                    box = new QMessageBox(QMessageBox::Warning, MainWindow::tr("SwayLab"),
                                          MainWindow::tr("Not done: %1").arg(what), QMessageBox::Ok, mw);
                    box->setObjectName("uncaughtProblem");
                    box->setAttribute(Qt::WA_DeleteOnClose);
                    box->open();
                }
                break;
            }
        return false;
    }
}

}  // namespace swaylab
