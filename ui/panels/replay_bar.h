#pragma once
// The replay bar (docs/gui.md, "Replaying a recording"): which recording is shown, a time
// slider over it, play/pause, the speed (0.25x to 4x) and the way back to the live loop.
// It only keeps the replay's clock; the main window moves the plots' cursor and the 3D
// crane to timeChanged()'s time.
#include <QColor>
#include <QElapsedTimer>
#include <QList>
#include <QStringList>
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace cranelab::ui {

class ReplayBar : public QWidget {
  Q_OBJECT
 public:
  explicit ReplayBar(QWidget* parent = nullptr);
  /// A new recording from t0 to t1 (s): the clock at t0, paused.
  void setRun(const QString& title, const QString& summary, double t0_s, double t1_s);
  double time() const { return t_s_; }
  /// Moves the clock (clamped to the run) and says so.
  void setTime(double t_s);
  bool playing() const;
  void setPlaying(bool on);
  /// The runs overlaid (run 2, 3, ...), each named in its colour after the replayed one;
  /// the names are elided alike when they do not all fit the bar, or left out ("■ 2 ■ 3")
  /// when even that would not. The tooltip has them whole.
  void setOverlays(const QStringList& names, const QList<QColor>& colours);
  QString overlaysText() const;     ///< the line shown (rich text)
  QString overlaysToolTip() const;  ///< "2: NAME" a line per run, the names whole
  double speed() const;
  void setSpeed(double factor);  ///< one of 0.25, 0.5, 1, 2, 4

  QSlider* slider() const { return slider_; }
  QPushButton* playButton() const { return play_; }
  QPushButton* liveButton() const { return live_; }

 signals:
  void timeChanged(double t_s);
  /// "Back to live": leave the replay and connect again.
  void liveRequested();

 private:
  void tick();
  void showTime();
  static constexpr int kSliderSteps = 10000;
  QLabel* title_;
  QLabel* overlays_;
  QSlider* slider_;
  QLabel* clock_;
  QPushButton* play_;
  QComboBox* speed_;
  QPushButton* live_;
  QTimer* timer_;
  QElapsedTimer wall_;
  double t0_s_ = 0.0, t1_s_ = 1.0, t_s_ = 0.0;
};

}  // namespace cranelab::ui
