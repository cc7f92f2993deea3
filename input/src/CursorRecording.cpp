// CursorRecording: JSON-lines recorder of CursorHub updates and the replay source.
#include "input/CursorRecording.h"

#include "input/CursorHub.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace input {

namespace {
const QString kFormat = QStringLiteral("stringsculpt-cursor-recording");
constexpr qsizetype kMaxLineBytes = 64 * 1024;
constexpr size_t kMaxUpdates = 50'000'000;
} // namespace

QByteArray encodeRecordedUpdate(const RecordedUpdate& u) {
    const CursorState& s = u.state;
    const QJsonObject o{
        {QStringLiteral("t"), double(u.offsetUs)},
        {QStringLiteral("name"), s.name},
        {QStringLiteral("p"), QJsonArray{s.position.x(), s.position.y(), s.position.z()}},
        {QStringLiteral("q"),
         QJsonArray{s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()}},
        {QStringLiteral("b"), double(s.buttons)},
        {QStringLiteral("v"), s.valid},
    };
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

std::optional<RecordedUpdate> decodeRecordedUpdate(const QByteArray& line) {
    const QJsonDocument doc = QJsonDocument::fromJson(line);
    if (!doc.isObject())
        return std::nullopt;
    const QJsonObject o = doc.object();
    const QJsonArray p = o.value(QStringLiteral("p")).toArray(),
                     q = o.value(QStringLiteral("q")).toArray();
    if (!o.value(QStringLiteral("t")).isDouble() || !o.value(QStringLiteral("name")).isString() ||
        p.size() != 3 || q.size() != 4)
        return std::nullopt;
    RecordedUpdate u;
    u.offsetUs = qint64(o.value(QStringLiteral("t")).toDouble());
    u.state.name = o.value(QStringLiteral("name")).toString();
    u.state.position = Eigen::Vector3d(p[0].toDouble(), p[1].toDouble(), p[2].toDouble());
    u.state.orientation =
        Eigen::Quaterniond(q[0].toDouble(), q[1].toDouble(), q[2].toDouble(), q[3].toDouble());
    u.state.buttons = quint32(o.value(QStringLiteral("b")).toDouble());
    u.state.valid = o.value(QStringLiteral("v")).toBool();
    u.state.fields = CursorState::All;
    if (u.offsetUs < 0 || u.state.name.isEmpty() || !u.state.position.allFinite() ||
        !u.state.orientation.coeffs().allFinite() || u.state.orientation.norm() < 1e-9)
        return std::nullopt;
    return u;
}

CursorRecorder::CursorRecorder(CursorHub* hub, QObject* parent) : QObject(parent), hub_(hub) {
    connect(hub, &CursorHub::cursorUpdated, this, &CursorRecorder::record);
}

CursorRecorder::~CursorRecorder() {
    stop();
}

bool CursorRecorder::start(const QString& path, QString* error) {
    stop();
    file_.setFileName(path);
    if (!file_.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        if (error)
            *error = file_.errorString();
        return false;
    }
    const QJsonObject header{
        {QStringLiteral("format"), kFormat},
        {QStringLiteral("version"), 1},
        {QStringLiteral("startedUtc"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    file_.write(QJsonDocument(header).toJson(QJsonDocument::Compact) + '\n');
    count_ = 0;
    clock_.start();
    return true;
}

void CursorRecorder::stop() {
    if (file_.isOpen())
        file_.close();
}

void CursorRecorder::record(const QString& cursorName) {
    if (!file_.isOpen())
        return;
    const std::optional<CursorState> s = hub_->state(cursorName);
    if (!s)
        return;
    file_.write(encodeRecordedUpdate({clock_.nsecsElapsed() / 1000, *s}) + '\n');
    if (++count_ % 256 == 0)
        file_.flush();
}

ReplayCursorSource::ReplayCursorSource(QObject* parent) : CursorSource(parent) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, &ReplayCursorSource::emitDue);
}

bool ReplayCursorSource::load(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = file.errorString();
        return false;
    }
    const QJsonObject header = QJsonDocument::fromJson(file.readLine(kMaxLineBytes)).object();
    if (header.value(QStringLiteral("format")).toString() != kFormat) {
        if (error)
            *error = QStringLiteral("%1 is not a cursor recording").arg(path);
        return false;
    }
    std::vector<RecordedUpdate> updates;
    skipped_ = 0;
    while (!file.atEnd() && updates.size() < kMaxUpdates) {
        const QByteArray line = file.readLine(kMaxLineBytes).trimmed();
        if (line.isEmpty())
            continue;
        if (auto u = decodeRecordedUpdate(line))
            updates.push_back(std::move(*u));
        else
            ++skipped_;
    }
    setUpdates(std::move(updates));
    return true;
}

void ReplayCursorSource::setUpdates(std::vector<RecordedUpdate> updates) {
    stop();
    updates_ = std::move(updates);
    std::stable_sort(
        updates_.begin(), updates_.end(),
        [](const RecordedUpdate& a, const RecordedUpdate& b) { return a.offsetUs < b.offsetUs; });
    next_ = 0;
}

void ReplayCursorSource::start(double speed) {
    speed_ = speed;
    next_ = 0;
    playedBeforeUs_ = 0;
    paused_ = false;
    clock_.start();
    timer_.start(0);
}

void ReplayCursorSource::stop() {
    timer_.stop();
    paused_ = false;
}

void ReplayCursorSource::pause() {
    if (paused_ || !timer_.isActive())
        return;
    playedBeforeUs_ = qint64(playedUs());
    paused_ = true;
    timer_.stop();
}

void ReplayCursorSource::resume() {
    if (!paused_)
        return;
    paused_ = false;
    clock_.start();
    timer_.start(0);
}

double ReplayCursorSource::playedUs() const {
    return double(playedBeforeUs_) + (paused_ ? 0.0 : double(clock_.nsecsElapsed()) / 1000.0);
}

void ReplayCursorSource::emitDue() {
    const bool fast = !(speed_ > 0.0);
    const double nowUs = playedUs() * (fast ? 0.0 : speed_);
    const qint64 base = updates_.empty() ? 0 : updates_.front().offsetUs;
    for (int burst = 0; next_ < updates_.size() && burst < 1000; ++burst) {
        const RecordedUpdate& u = updates_[next_];
        if (!fast && double(u.offsetUs - base) > nowUs)
            break;
        CursorState s = u.state;
        s.timestampUs = CursorHub::nowUs();
        ++next_;
        emit cursorChanged(s);
    }
    if (next_ >= updates_.size()) {
        emit finished();
        return;
    }
    int waitMs = 0;
    if (!fast) {
        const double dueUs = double(updates_[next_].offsetUs - base) / speed_;
        const double elapsedUs = playedUs();
        waitMs = int(std::clamp((dueUs - elapsedUs) / 1000.0, 0.0, 1000.0));
    }
    timer_.start(waitMs);
}

} // namespace input
