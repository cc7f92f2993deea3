// The status bar's view of recording and replaying the cursor stream (DeviceServices):
// RecordingIndicator — a red dot, the time since the recording began and the updates recorded,
// shown only while recording; ReplayBar — the file being replayed, its progress, Pause/Resume
// and Stop, shown only while a replay runs. Both observe DeviceServices and own no service.
#pragma once

#include <QLabel>
#include <QWidget>

class QProgressBar;
class QPushButton;
class QTimer;

namespace app {

class DeviceServices;

class RecordingIndicator : public QLabel {
    Q_OBJECT
public:
    explicit RecordingIndicator(DeviceServices& devices, QWidget* parent = nullptr);
    /// "REC 0:12 · 1,234 updates" (after a red dot).
    static QString format(qint64 elapsedMs, quint64 updates);

private:
    void refresh();
    DeviceServices& devices_;
    QTimer* timer_;
};

class ReplayBar : public QWidget {
    Q_OBJECT
public:
    explicit ReplayBar(DeviceServices& devices, QWidget* parent = nullptr);
    QProgressBar* progress() const { return progress_; }
    QPushButton* pauseButton() const { return pause_; }
    QPushButton* stopButton() const { return stop_; }

private:
    void refresh();
    DeviceServices& devices_;
    QLabel* label_;
    QProgressBar* progress_;
    QPushButton* pause_;
    QPushButton* stop_;
    QTimer* timer_;
};

} // namespace app
