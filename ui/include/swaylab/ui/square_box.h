#pragma once
// Keeps one child square and centred (stabilograms and the LOS screen: 1 mm or 1° is the same
// length on both axes and no space is wasted on either).
#include <QResizeEvent>
#include <QWidget>

namespace swaylab {

class SquareBox : public QWidget {
  public:
    SquareBox(QWidget* child, QWidget* parent = nullptr) : QWidget(parent), child_(child) {
        child_->setParent(this);
        setMinimumSize(child->minimumSize());
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    }
    QSize sizeHint() const override { return {420, 420}; }

  protected:
    void resizeEvent(QResizeEvent* e) override {
        const int side = std::min(e->size().width(), e->size().height());
        child_->setGeometry((e->size().width() - side) / 2, (e->size().height() - side) / 2, side, side);
    }

  private:
    QWidget* child_;
};

}  // namespace swaylab
