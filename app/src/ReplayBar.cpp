// The recording indicator and the replay bar (see ReplayBar.h).
#include "ReplayBar.h"

#include "DeviceServices.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>

namespace app {

RecordingIndicator::RecordingIndicator(DeviceServices& devices, QWidget* parent)
    : QLabel(parent), devices_(devices) {
    setObjectName(QStringLiteral("RecordingIndicator"));
    setTextFormat(Qt::RichText);
    setToolTip(tr("Recording every cursor update (Devices → Stop Recording)"));
    timer_ = new QTimer(this);
    timer_->setInterval(250);
    connect(timer_, &QTimer::timeout, this, &RecordingIndicator::refresh);
    connect(&devices_, &DeviceServices::recordingChanged, this, [this](bool on) {
        if (on)
            timer_->start();
        else
            timer_->stop();
        refresh();
    });
    refresh();
}

QString RecordingIndicator::format(qint64 elapsedMs, quint64 updates) {
    const qint64 s = elapsedMs / 1000;
    return tr("REC %1:%2 · %3 updates")
        .arg(s / 60)
        .arg(s % 60, 2, 10, QLatin1Char('0'))
        .arg(QLocale().toString(qulonglong(updates)));
}

void RecordingIndicator::refresh() {
    const bool on = devices_.isRecording();
    if (on)
        setText(QStringLiteral("<span style='color:#d00000'>●</span> ") +
                format(devices_.recordingElapsedMs(), devices_.recordedCount()).toHtmlEscaped());
    setVisible(on);
}

ReplayBar::ReplayBar(DeviceServices& devices, QWidget* parent)
    : QWidget(parent), devices_(devices) {
    setObjectName(QStringLiteral("ReplayBar"));
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    label_ = new QLabel(this);
    progress_ = new QProgressBar(this);
    progress_->setObjectName(QStringLiteral("ReplayProgress"));
    progress_->setMaximumWidth(160);
    progress_->setTextVisible(true);
    pause_ = new QPushButton(tr("Pause"), this);
    pause_->setObjectName(QStringLiteral("ReplayPause"));
    stop_ = new QPushButton(tr("Stop"), this);
    stop_->setObjectName(QStringLiteral("ReplayStop"));
    stop_->setToolTip(tr("Stop the replay; its cursors become untracked"));
    row->addWidget(label_);
    row->addWidget(progress_);
    row->addWidget(pause_);
    row->addWidget(stop_);
    connect(pause_, &QPushButton::clicked, this,
            [this] { devices_.setReplayPaused(!devices_.replayPaused()); });
    connect(stop_, &QPushButton::clicked, this, [this] { devices_.stopReplay(); });
    timer_ = new QTimer(this);
    timer_->setInterval(100);
    connect(timer_, &QTimer::timeout, this, &ReplayBar::refresh);
    connect(&devices_, &DeviceServices::replayChanged, this, [this] {
        if (devices_.isReplaying())
            timer_->start();
        else
            timer_->stop();
        refresh();
    });
    refresh();
}

void ReplayBar::refresh() {
    const bool on = devices_.isReplaying();
    setVisible(on);
    if (!on)
        return;
    label_->setText(tr("Replaying %1").arg(QFileInfo(devices_.replayPath()).fileName()));
    progress_->setMaximum(std::max(1, devices_.replayLength()));
    progress_->setValue(devices_.replayPosition());
    pause_->setText(devices_.replayPaused() ? tr("Resume") : tr("Pause"));
}

} // namespace app
