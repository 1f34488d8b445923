#pragma once
// Plot conventions shared by the live view, the LOS screen and the review.
#include <qcustomplot.h>

namespace swaylab {

/// The legend in a row of its own below the axes, items side by side: over the data it hid a
/// quarter of the live stabilogram at 1280 × 800, and the LOS screen's top target.
/// `columns` items in a row before the next (0: all in one row); narrow plots wrap.
inline void legendBelow(QCustomPlot* p, const QFont& font, int columns = 0) {
    p->legend->setVisible(true);
    p->legend->setFont(font);
    p->legend->setBorderPen(Qt::NoPen);
    p->axisRect()->insetLayout()->take(p->legend);
    p->plotLayout()->addElement(1, 0, p->legend);
    if (columns > 0) p->legend->setWrap(columns);
    p->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);  // the items laid out again
    p->plotLayout()->setRowStretchFactor(1, 0.001);
}

}  // namespace swaylab
