// CursorRecording: record every CursorHub update to a JSON-lines file and replay it as a
// CursorSource, at the recorded pace, scaled, or as fast as possible (tests).
// File: line 1 {"format":"stringsculpt-cursor-recording","version":1,"startedUtc":"..."}, then one
// object per update: {"t":<µs since start>,"name":"right hand","p":[x,y,z] (scene mm),
// "q":[w,x,y,z],"b":<buttons>,"v":<valid>}. Doubles are written shortest-round-trip, so a replay
// gives back the same numbers.
#pragma once

#include "input/CursorSource.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTimer>

#include <optional>
#include <vector>

namespace input {

class CursorHub;

struct RecordedUpdate {
    qint64 offsetUs = 0;
    CursorState state;
};

QByteArray encodeRecordedUpdate(const RecordedUpdate& update);
std::optional<RecordedUpdate> decodeRecordedUpdate(const QByteArray& line);

class CursorRecorder : public QObject {
    Q_OBJECT
public:
    explicit CursorRecorder(CursorHub* hub, QObject* parent = nullptr);
    ~CursorRecorder() override;

    bool start(const QString& path, QString* error = nullptr);
    void stop();
    bool isRecording() const { return file_.isOpen(); }
    quint64 recordedCount() const { return count_; }

private:
    void record(const QString& cursorName);

    CursorHub* hub_;
    QFile file_;
    QElapsedTimer clock_;
    quint64 count_ = 0;
};

class ReplayCursorSource : public CursorSource {
    Q_OBJECT
public:
    explicit ReplayCursorSource(QObject* parent = nullptr);

    QString sourceName() const override { return QStringLiteral("replay"); }
    Space space() const override { return Space::Scene; } ///< recordings hold calibrated poses

    /// Reads a recording; bad lines are skipped and counted (skippedLines()).
    bool load(const QString& path, QString* error = nullptr);
    void setUpdates(std::vector<RecordedUpdate> updates);
    const std::vector<RecordedUpdate>& updates() const { return updates_; }
    int skippedLines() const { return skipped_; }

    /// speed 1 = recorded pace, 2 = twice as fast; <= 0 = as fast as the event loop allows.
    void start(double speed = 1.0);
    void stop();
    /// Holds the replay where it is; resume() goes on at the recorded pace from there.
    void pause();
    void resume();
    bool isPaused() const { return paused_; }
    bool isPlaying() const { return timer_.isActive(); }
    size_t position() const { return next_; }

signals:
    void finished();

private:
    void emitDue();

    std::vector<RecordedUpdate> updates_;
    int skipped_ = 0;
    size_t next_ = 0;
    double speed_ = 1.0;
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 playedBeforeUs_ = 0; ///< wall µs played before the last pause
    bool paused_ = false;
    double playedUs() const;
};

} // namespace input
